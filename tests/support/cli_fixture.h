#pragma once
// Runs the phongc executable as a build step or a CI job would: a fixture
// with its own temporary folder, and the exit status, stdout and stderr of
// each command.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
    dir_ = fs::temp_directory_path() / ("phongc_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs phongc with `args` (already shell-quoted where needed), with
  // `environment` ("NAME=value ...") added to the test's own.
  Outcome phongc(const std::string& args, const std::string& environment = "") const {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = (environment.empty() ? "" : "env " + environment + " ") + std::string(PHONGC_BINARY) +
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
  std::size_t files_in_dir() const {
    return std::distance(fs::directory_iterator(dir_), fs::directory_iterator());
  }
  fs::path dir_;
};

}  // namespace phongc::testing_support
