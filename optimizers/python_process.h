#pragma once

// The Python process that runs one `python:` cell (optimizers/python_optimizer.h): `python3 -m
// quadtune._cell` (python/quadtune/_cell.py), with its end of a socket pair as file descriptor 3,
// stdin from /dev/null and stdout onto stderr (a Python optimizer's prints must not mix with
// `quadtune tune --json`'s record), in a process group of its own (a Ctrl-C stops the campaign,
// which then ends the process, rather than raising KeyboardInterrupt in the user's code).
//
// The interpreter is $QUADTUNE_PYTHON, else the one CMake found (QUADTUNE_PYTHON_EXECUTABLE).
// The package comes first on its PYTHONPATH: $QUADTUNE_PYTHONPATH, else the build tree's
// python/ beside the running program, else the installed package's directory relative to the
// program (QUADTUNE_PYTHON_PACKAGE_DIR), else wherever the interpreter finds it. For
// determinism, PYTHONHASHSEED is 0 and the numeric libraries run one thread (OMP_NUM_THREADS,
// OPENBLAS_NUM_THREADS, MKL_NUM_THREADS), unless set already.

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <string>

namespace quadtune {

class PythonProcess {
 public:
  // Starts the process; throws ExternalOptimizerFailed (optimizers/context.h) if it cannot.
  PythonProcess();
  // Kills (SIGKILL) and reaps a process that has not been waited for.
  ~PythonProcess();
  PythonProcess(const PythonProcess&) = delete;
  PythonProcess& operator=(const PythonProcess&) = delete;

  // The `head` and `body` bytes, one after the other; false when the process has gone (its end
  // is closed).
  bool send(const void* head, std::size_t head_bytes, const void* body, std::size_t body_bytes);
  // Exactly `bytes`; false when the process has gone first.
  bool receive(void* data, std::size_t bytes);
  // Whether receive() would not wait (bytes have come, or the process has gone), waiting up to
  // `timeout` for it.
  bool ready(std::chrono::milliseconds timeout);
  // Waits for the process to end and says how: "exited with status 0", "was killed by SIGSEGV".
  std::string wait();

  // The interpreter and the package directory put first on its path ("" when none was found).
  static std::string interpreter();
  static std::string package_directory();

 private:
  pid_t pid_ = -1;
  int socket_ = -1;
};

}  // namespace quadtune
