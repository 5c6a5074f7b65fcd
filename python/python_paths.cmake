# Where the Python package lives (docs/python.md): in the build tree, build/python (the one
# PYTHONPATH to set, and what `quadtune` beside it finds for its python: cells), and installed,
# Debian's dist-packages directory for the prefix: lib/python3/dist-packages under /usr (as
# Debian's own packages), lib/python3.X/dist-packages under any other prefix (as pip does under
# /usr/local, which Debian's python3 searches). QUADTUNE_PYTHON_PACKAGE_DIR is the installed one
# relative to the installed tool, which starts the python: cells' processes.
set(QUADTUNE_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(QUADTUNE_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING
  "Where `cmake --install` puts the Python package, relative to the prefix")
file(RELATIVE_PATH QUADTUNE_PYTHON_PACKAGE_DIR ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${QUADTUNE_PYTHON_INSTALL_DIR})
