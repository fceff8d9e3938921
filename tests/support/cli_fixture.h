#pragma once
// Runs the phongc executable as a build step or a CI job would: a fixture
// with its own temporary folder (the commands' working directory too, so a
// relative output lands there), and the exit status, stdout and stderr of
// each command.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "support/temp_dir.h"

namespace phongc::testing_support {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_.emplace();
    dir_ = temp_->path();
  }
  void TearDown() override { temp_.reset(); }

  // Runs phongc with `args` (already shell-quoted where needed), with
  // `environment` ("NAME=value ...") added to the test's own.
  Outcome phongc(const std::string& args, const std::string& environment = "") const {
    const fs::path err = dir_ / "stderr.txt";
    // TempDir's name has no quote (it is made of the test's name, sanitised).
    const std::string command = "cd '" + dir_.string() + "' && " +
                                (environment.empty() ? "" : "env " + environment + " ") + std::string(PHONGC_BINARY) +
                                " " + args + " 2>" + err.string();
    Outcome o;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) o.out.append(buffer, n);
    const int raw = ::pclose(pipe);
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.err = read_file(err);
    fs::remove(err);
    return o;
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string example(const std::string& name) {
    return (fs::path(PHONGC_SOURCE_DIR) / "examples" / (name + ".json")).string();
  }
  std::size_t files_in_dir() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
  std::optional<TempDir> temp_;
  fs::path dir_;
};

}  // namespace phongc::testing_support
