// SPDX-License-Identifier: BSD-3-Clause
// The `neuraltailor` command as users start it: it sets OpenMP's passive wait
// policy (unless the user chose one) and runs the program itself,
// `neuraltailor-main` next to it, with the same arguments.
//
// OpenMP reads its wait policy once, while it loads, before main. With the
// default (spinning) policy and a busy second core, torch ran 10x slower on a
// 2-core machine. Setting it here, in a program that loads neither torch nor
// OpenMP, costs a millisecond; the program starting itself again to set it
// cost a second start-up of torch (about 1 s per command).
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int, char** argv) {
  ::setenv("OMP_WAIT_POLICY", "passive", 0);
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "neuraltailor: cannot find its own executable (/proc/self/exe): %s\n", std::strerror(errno));
    return 127;
  }
  self[n] = '\0';
  std::string program(self);
  program = program.substr(0, program.rfind('/') + 1) + "neuraltailor-main";
  ::execv(program.c_str(), argv);
  std::fprintf(stderr, "neuraltailor: cannot start %s: %s\n", program.c_str(), std::strerror(errno));
  return 127;
}
