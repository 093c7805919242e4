// "Did you mean": the candidate nearest a mistyped name, for error messages.
#pragma once

#include <string>
#include <vector>

namespace footfall::runtime::detail {

/// The candidate with the fewest single-character edits (insert, delete, substitute, swap
/// of neighbours) from `name`, if that is at most a third of its length (at least 1, and
/// at most 3); "" when none is that close. Ties go to the first candidate.
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace footfall::runtime::detail
