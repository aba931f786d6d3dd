// What Playback tells the HUD about a replay's front member: its role in
// words (replays/member_role.hpp), never the metadata's raw tokens.
#include <gtest/gtest.h>

#include "render/playback.hpp"
#include "render/style.hpp"
#include "replays/member_role.hpp"
#include "tests/render/two_unit_replay.hpp"

namespace micro3d::render {
namespace {

TEST(RoleWords, EveryTokenOfFrontSelectionInItsOrder) {
  EXPECT_EQ(replay::role_words("most-survival+most-damage-done"), "most survival, most damage");
  EXPECT_EQ(replay::role_words("most-damage-done+knee+most-survival"),
            "most damage, knee, most survival");
  EXPECT_EQ(replay::role_words("knee"), "knee");
  // Chosen by id: no role to tell.
  EXPECT_EQ(replay::role_words("member"), "");
  EXPECT_EQ(replay::role_words(""), "");
  // A co-evolution champion's role is already words.
  EXPECT_EQ(replay::role_words("generation 3 champion vs id 21"), "generation 3 champion vs id 21");
}

replay::Replay member_replay(const std::string& role) {
  replay::Replay r =
      test::two_unit_replay("roles", 2, {3000, 2000, 500}, [](int, replay::Frame& f) {
        f.px = {500, 1500}, f.py = {1000, 1000}, f.pz = {300, 100};
        f.hx = {1, -1};
      });
  r.meta.member.present = true;
  r.meta.member.id = 83;
  r.meta.member.role = role;
  r.meta.member.damage_done = 0.857;
  r.meta.member.survival = 1;
  return r;
}

TEST(PlaybackHud, TheFooterNamesTheMembersRolesInWords) {
  const RenderStyle style = load_style(MICRO3D_TEST_CONFIG_DIR "/render.yaml");
  const replay::Replay r = member_replay("most-survival+most-damage-done");
  const HudState hud = Playback(r, style).hud_at(1);
  EXPECT_EQ(hud.member,
            "member 83 (most survival, most damage)  damage done 0.857  survival 1.000");
  EXPECT_EQ(hud.member.find("most-"), std::string::npos) << hud.member;
}

TEST(PlaybackHud, AMemberChosenByItsIdHasNoRoleInBrackets) {
  const RenderStyle style = load_style(MICRO3D_TEST_CONFIG_DIR "/render.yaml");
  const replay::Replay r = member_replay("member");
  EXPECT_EQ(Playback(r, style).hud_at(0).member, "member 83  damage done 0.857  survival 1.000");
}

}  // namespace
}  // namespace micro3d::render
