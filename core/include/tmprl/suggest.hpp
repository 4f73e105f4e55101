#pragma once
// Help for a typo: the known names closest to what was typed, for errors such as
//
//   unknown landmark 'mail_rom'; did you mean 'mail_room'? (known: lobby, mail_room, start_area)
//
// Closeness is the optimal-string-alignment edit distance (insertions, deletions, substitutions
// and swaps of neighbours each cost 1), ignoring case; a name is close when it is at most a
// third of the typed length away (at least 1, at most 3), or when one name starts with the other.

#include <string>
#include <vector>

namespace tmprl {

/// Edits between a and b (case-insensitive).
int editDistance(const std::string& a, const std::string& b);

/// The known names close to `typed`, closest first (ties in the order given).
std::vector<std::string> closestNames(const std::string& typed, const std::vector<std::string>& known);

/// "unknown KIND 'typed'", then "; did you mean 'x'?" when a known name is close, then the
/// known names "(known: a, b, c)" when there are at most `list_up_to` of them.
std::string unknownName(const std::string& kind, const std::string& typed,
                        const std::vector<std::string>& known, std::size_t list_up_to = 12);

}  // namespace tmprl
