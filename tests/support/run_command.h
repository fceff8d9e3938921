#pragma once
// Runs a shell command and returns what it wrote on stdout, with pclose's
// status in `status` (-1 when it could not start).
#include <cstdio>
#include <string>

namespace phongc::testing_support {

inline std::string run_and_capture(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  status = ::pclose(pipe);
  return out;
}

}  // namespace phongc::testing_support
