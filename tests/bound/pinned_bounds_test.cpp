// Every error bound, pinned: the bounds of pinned_cases.h (every example and
// 40 random scenes, every tier and graph-changing option) against the ones
// written in pinned_bounds.txt, byte for byte. A change to the walk that
// moves any bound by one bit in any sample fails here, by case and line.
// An intended change regenerates the file (pin_bounds.cpp says how) and says
// why in its commit, with the figures in docs/ updated to match.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "bound/pinned_cases.h"

namespace phongc {
namespace {

const std::filesystem::path kPinnedFile = std::filesystem::path(PHONGC_SOURCE_DIR) / "tests/bound/pinned_bounds.txt";

// Where two case texts differ: the first bound line that does (a listed
// sample or the largest), else the header with its digest.
std::string first_difference(const std::string& pinned, const std::string& now) {
  std::istringstream a(pinned), b(now);
  std::string x, y, header;
  for (int line = 0;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, x)), more_b = static_cast<bool>(std::getline(b, y));
    if (!more_a && !more_b) return header.empty() ? "(no line differs)" : header;
    const std::string difference =
        "pinned: " + (more_a ? x : std::string("(end)")) + "\n    now:    " + (more_b ? y : std::string("(end)"));
    if (more_a && more_b && x == y) continue;
    if (line > 0) return difference;
    header = difference + "\n    (only the digest: a sample not listed moved)";
  }
}

TEST(PinnedBounds, EveryBoundIsTheOnePinned) {
  std::ifstream in(kPinnedFile, std::ios::binary);
  ASSERT_TRUE(in) << "cannot read " << kPinnedFile << ": build/tests/bound/pin_bounds writes it";
  const std::string text(std::istreambuf_iterator<char>(in), {});
  std::map<std::string, std::string> pinned;
  for (auto& c : test::parse_pinned_file(text)) pinned.emplace(c.name, std::move(c.text));

  const std::vector<test::PinnedCase> now = test::pinned_cases();
  std::size_t differ = 0;
  for (const auto& c : now) {
    const auto it = pinned.find(c.name);
    if (it == pinned.end()) {
      ADD_FAILURE() << "case " << c.name << " is not pinned";
      ++differ;
      continue;
    }
    if (it->second != c.text) {
      ADD_FAILURE() << "case " << c.name << " moved:\n    " << first_difference(it->second, c.text);
      ++differ;
    }
    pinned.erase(it);
  }
  for (const auto& [name, unused] : pinned) {
    ADD_FAILURE() << "pinned case " << name << " is no longer computed";
    ++differ;
  }
  EXPECT_EQ(differ, 0u) << differ << " of " << now.size() << " cases differ from " << kPinnedFile;
  // The file is exactly what the cases print: nothing else hides in it.
  EXPECT_EQ(text, test::pinned_file(now)) << kPinnedFile << " is not byte for byte what pin_bounds writes";
}

}  // namespace
}  // namespace phongc
