#pragma once
// A front member's role in words. The metadata keeps the role as front
// selection wrote it (micro/front_selection.hpp): tokens joined by '+',
// "most-survival+most-damage-done"; people read "most survival, most
// damage". The one table from tokens to words, for the renderer's HUD and
// reel captions and the recorder's side labels alike.
#include <string>

namespace micro3d::replay {

// Each '+'-joined token in words, joined by ", " in the role's order; a
// token the table does not know (a co-evolution champion's "generation 3
// champion vs id 21") is kept as it is, and "member" (a member chosen by
// its id, no role to tell) gives nothing. An empty role gives "".
std::string role_words(const std::string& role);

}  // namespace micro3d::replay
