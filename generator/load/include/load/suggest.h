#pragma once
#include <optional>
#include <string_view>
#include <vector>

namespace phongc::load {

// Edit distance counting an insertion, a deletion, a substitution or a swap
// of two neighbouring bytes as one edit (optimal string alignment), so the
// usual typos ("colour", "ambeint") are all close.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` when it is at most `max_distance` edits
// away; ties go to the earliest candidate.
std::optional<std::string_view> closest(std::string_view word, const std::vector<std::string_view>& candidates,
                                        std::size_t max_distance = 2);

}  // namespace phongc::load
