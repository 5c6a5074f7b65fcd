# The Python package quadtune (docs/python.md): the extension module quadtune._quadtune (pybind11)
# and the pure-Python parts, assembled in build/python so that PYTHONPATH=build/python imports it,
# and installed into Debian's dist-packages (python/python_paths.cmake).

pybind11_add_module(quadtune_python MODULE NO_EXTRAS
  src/module.cpp
  src/conversions.cpp
  src/problem_bindings.cpp
  src/parallel_rows.cpp
  src/flight_bindings.cpp
  src/run_bindings.cpp)
set_target_properties(quadtune_python PROPERTIES OUTPUT_NAME _quadtune
  LIBRARY_OUTPUT_DIRECTORY ${QUADTUNE_PYTHON_BUILD_DIR}/quadtune)
target_include_directories(quadtune_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(quadtune_python PRIVATE QUADTUNE_VERSION="${PROJECT_VERSION}")
target_link_libraries(quadtune_python PRIVATE quadtune quadtune_reports quadtune_flags)
# Only the libraries the module calls: MPI, which only `quadtune campaign` under mpirun uses, is
# left out.
target_link_options(quadtune_python PRIVATE LINKER:--as-needed)
if(QUADTUNE_WITH_PAGMO AND QUADTUNE_PAGMO_SHARED)
  # The shared libpagmo ahead of the archive that Pagmo::pagmo names in this build (see the top
  # CMakeLists.txt), which is not position-independent: its symbols are then all defined when the
  # linker reaches the archive, which adds nothing.
  target_link_libraries(quadtune_python PRIVATE ${QUADTUNE_PAGMO_SHARED})
endif()

# The pure-Python files, copied beside the module whenever they change.
set(python_files
  quadtune/__init__.py
  quadtune/_errors.py
  quadtune/_cell.py
  quadtune/examples/__init__.py
  quadtune/examples/scipy_de.py
  quadtune/examples/nelder_mead.py
  quadtune/examples/optuna_tpe.py
  quadtune/examples/deap_cmaes.py)
set(copied "")
foreach(file IN LISTS python_files)
  add_custom_command(OUTPUT ${QUADTUNE_PYTHON_BUILD_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${file}
            ${QUADTUNE_PYTHON_BUILD_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND copied ${QUADTUNE_PYTHON_BUILD_DIR}/${file})
endforeach()
add_custom_target(quadtune_python_files ALL DEPENDS ${copied})
add_dependencies(quadtune_python quadtune_python_files)
# The tool's python: cells need the package beside it.
add_dependencies(quadtune_cli quadtune_python)

install(TARGETS quadtune_python LIBRARY DESTINATION ${QUADTUNE_PYTHON_INSTALL_DIR}/quadtune)
install(DIRECTORY quadtune/ DESTINATION ${QUADTUNE_PYTHON_INSTALL_DIR}/quadtune
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

if(QUADTUNE_BUILD_TESTS)
  # python/tests with pytest (Debian python3-pytest), against the built package and tool.
  add_test(NAME Python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${QUADTUNE_PYTHON_BUILD_DIR};QUADTUNE_CLI=$<TARGET_FILE:quadtune_cli>;PYTHONDONTWRITEBYTECODE=1")
  # The installed package and tool (python/tests/run_installed.cmake).
  add_test(NAME Python.Installed
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPYTHON=${Python3_EXECUTABLE}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed
            -DPACKAGE_DIR=${QUADTUNE_PYTHON_INSTALL_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_installed.cmake)
  set_tests_properties(Python.Installed PROPERTIES TIMEOUT 300)
endif()
