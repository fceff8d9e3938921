#pragma once
// A test's own temporary folder: new and unique (mkdtemp) under the system's
// temporary directory, so tests running at once (ctest -j, two checkouts, two
// users) never share or delete each other's files, and removed with all it
// holds when the test ends. Named after the running test, so a folder left
// by a crashed run says whose it was.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cctype>
#include <cerrno>
#include <filesystem>
#include <string>
#include <system_error>

namespace phongc::testing_support {

class TempDir {
 public:
  TempDir() {
    std::string name = "phongc_";
    if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info()) {
      // Parameterised names hold '/': keep the folder's name one plain component.
      for (const char c : std::string(test->test_suite_name()) + "." + test->name())
        name += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
      name += "_";
    }
    std::string pattern = (std::filesystem::temp_directory_path() / (name + "XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::system_error(errno, std::generic_category(), "mkdtemp " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;  // A destructor cannot fail the test; what is left says whose it is.
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace phongc::testing_support
