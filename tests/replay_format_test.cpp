// The .m3r format on its own: round trip, seeking, quantisation bounds,
// atomic streaming writes, and damaged files (every truncation, every bit flip).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"
#include "replays/replay_writer.hpp"

namespace micro3d::replay {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("micro3d_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// Two flyers circling and a walker on a line; the walker is shot down at
// tick `death_tick`. Values are arbitrary reals (not on any grid).
Replay constructed_replay(int frames, int death_tick) {
  Replay r;
  r.meta.program = "test";
  r.meta.scenario = "constructed";
  r.meta.seed = 42;
  r.meta.dt = 0.1;
  r.meta.tick_limit = frames + 10;
  r.meta.world_min = {0, 0, 0};
  r.meta.world_max = {1000, 1000, 100};
  r.meta.types = {{"Flyer", 80, 64, 256, 1.1, 20}, {"Walker", 160, 40, 224, 1.24, 32}};
  r.meta.units = {{0, 0}, {0, 0}, {1, 1}};
  r.meta.sides[0] = {"player", "params", "target: nearest-enemy\n", "kiting.yaml"};
  r.meta.sides[1] = {"opponent", "baseline", "x: 1\n", ""};
  r.meta.member = {true, "runs/a", "knee", 17, 0.25, 0.75, 3, 9, 1};
  r.meta.inputs = {{"world.yaml", "world: {}\n"}, {"units.yaml", "units: {}\n"}};
  double hp_walker = 160;
  for (int t = 0; t < frames; ++t) {
    Frame f;
    f.resize(3);
    f.tick = t;
    for (int i = 0; i < 2; ++i) {
      const double a = 0.3 * t * 0.1 + i * std::numbers::pi;  // the flyers opposite
      f.px[i] = 500 + 200 * std::cos(a) + 0.123456 * i;
      f.py[i] = 500 + 200 * std::sin(a);
      f.pz[i] = 50 + 10 * std::sin(0.05 * t + i);
      f.vx[i] = -60 * std::sin(a);
      f.vy[i] = 60 * std::cos(a);
      f.vz[i] = 0.5 * std::cos(0.05 * t + i);
      f.hx[i] = -std::sin(a), f.hy[i] = std::cos(a), f.hz[i] = 0;
      f.hp[i] = 80;
      f.cooldown[i] = std::fmod(t * 0.0909, 1.0);
      f.alive[i] = 1;
    }
    const bool walker_alive = t < death_tick;
    const int walker_t = std::min(t, death_tick);
    f.px[2] = 100 + 4.03 * walker_t, f.py[2] = 500, f.pz[2] = 20;
    f.vx[2] = walker_t > 0 ? 40.3 : 0, f.vy[2] = 0, f.vz[2] = 0;
    f.hx[2] = 1, f.hy[2] = 0, f.hz[2] = 0;
    if (t > 0 && t % 11 == 0 && t <= death_tick) {
      const double damage = std::min(20.0, hp_walker);
      hp_walker -= damage;
      r.shots.push_back({t, t % 2, 2, damage});
    }
    if (t == death_tick) hp_walker = 0, r.deaths.push_back({t, 2});
    f.hp[2] = hp_walker;
    f.cooldown[2] = 0;
    f.alive[2] = walker_alive;
    f.im_cell = {t / 20, -1};
    f.im_target[0] = {t / 20 * 100.0 + 50, 550, 45};
    r.frames.push_back(f);
  }
  r.summary.ticks = frames - 1;
  r.summary.alive = {2, death_tick < frames ? 0 : 1};
  r.summary.damage_dealt = {160 - hp_walker, 0};
  r.summary.total_hp = {160, 160};
  r.summary.winner = death_tick < frames ? 0 : -1;
  r.summary.damage_done = (160 - hp_walker) / 160;
  r.summary.survival = 1;
  return r;
}

void expect_close(const Frame& a, const Frame& b, const std::vector<std::uint8_t>& stored) {
  ASSERT_EQ(a.unit_count(), b.unit_count());
  for (int i = 0; i < a.unit_count(); ++i) {
    EXPECT_EQ(a.alive[i], b.alive[i]) << "tick " << a.tick << " unit " << i;
    if (!stored[i]) continue;
    EXPECT_LE(std::fabs(a.px[i] - b.px[i]), 1.0 / 512) << "tick " << a.tick;
    EXPECT_LE(std::fabs(a.py[i] - b.py[i]), 1.0 / 512);
    EXPECT_LE(std::fabs(a.pz[i] - b.pz[i]), 1.0 / 512);
    EXPECT_LE(std::fabs(a.vx[i] - b.vx[i]), 1.0 / 128);
    EXPECT_LE(std::fabs(a.vz[i] - b.vz[i]), 1.0 / 128);
    EXPECT_LE(std::fabs(a.hx[i] - b.hx[i]), 1.0 / 512);
    EXPECT_LE(std::fabs(a.hp[i] - b.hp[i]), 1.0 / 512);
    EXPECT_LE(std::fabs(a.cooldown[i] - b.cooldown[i]), 1.0 / 512);
  }
  EXPECT_EQ(a.im_cell, b.im_cell);
  for (int a3 = 0; a3 < 3; ++a3)
    EXPECT_LE(std::fabs(a.im_target[0][a3] - b.im_target[0][a3]), 1.0 / 512);
}

TEST(ReplayFormat, RoundTripKeepsEverythingWithinTheGrid) {
  const Replay original = constructed_replay(300, 77);
  const std::string path = temp_path("roundtrip.m3r");
  save_replay(path, original, 64);
  const Replay back = load_replay(path);
  fs::remove(path);

  EXPECT_EQ(back.meta.program, "test");
  EXPECT_EQ(back.meta.scenario, "constructed");
  EXPECT_EQ(back.meta.seed, 42u);
  EXPECT_EQ(back.meta.dt, 0.1);
  EXPECT_EQ(back.meta.world_max[2], 100);
  ASSERT_EQ(back.meta.types.size(), 2u);
  EXPECT_EQ(back.meta.types[1].name, "Walker");
  EXPECT_EQ(back.meta.types[1].weapon_range, 224);
  EXPECT_EQ(back.meta.units[2].side, 1);
  EXPECT_EQ(back.meta.sides[0].controller_text, "target: nearest-enemy\n");
  EXPECT_EQ(back.meta.member.role, "knee");
  EXPECT_EQ(back.meta.member.id, 17u);
  EXPECT_EQ(back.meta.member.front_size, 9);
  EXPECT_EQ(back.meta.member.side, 1);
  EXPECT_EQ(back.meta.sides[0].label, "kiting.yaml");
  EXPECT_EQ(back.meta.sides[1].label, "");
  EXPECT_EQ(back.meta.inputs, original.meta.inputs);
  EXPECT_EQ(back.summary.ticks, 299);
  EXPECT_EQ(back.summary.winner, 0);
  EXPECT_EQ(back.summary.damage_done, original.summary.damage_done);

  ASSERT_EQ(back.frames.size(), original.frames.size());
  std::vector<std::uint8_t> stored(3, 1);
  for (std::size_t t = 0; t < back.frames.size(); ++t) {
    EXPECT_EQ(back.frames[t].tick, static_cast<int>(t));
    expect_close(back.frames[t], original.frames[t], stored);
    stored = original.frames[t].alive;
  }
  // A dead unit keeps the values it died with.
  EXPECT_EQ(back.frames[200].px[2], back.frames[77].px[2]);
  EXPECT_EQ(back.frames[200].hp[2], 0);
  ASSERT_EQ(back.shots.size(), original.shots.size());
  for (std::size_t k = 0; k < back.shots.size(); ++k) {
    EXPECT_EQ(back.shots[k].tick, original.shots[k].tick);
    EXPECT_EQ(back.shots[k].shooter, original.shots[k].shooter);
    EXPECT_EQ(back.shots[k].damage, original.shots[k].damage);
  }
  ASSERT_EQ(back.deaths.size(), 1u);
  EXPECT_EQ(back.deaths[0].tick, 77);
}

// FNV-1a over everything a replay's frames and events hold, on the grids
// the file stores them on: equal digests, the same decoded replay.
std::uint64_t frames_digest(const Replay& r) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](std::int64_t v) {
    for (int k = 0; k < 8; ++k)
      h = (h ^ ((static_cast<std::uint64_t>(v) >> (8 * k)) & 0xFF)) * 0x100000001b3ull;
  };
  auto q = [](double v) { return std::llround(v * 65536); };  // every grid is at most 2^16 here
  for (const Frame& f : r.frames) {
    mix(f.tick);
    for (const auto* v :
         {&f.px, &f.py, &f.pz, &f.vx, &f.vy, &f.vz, &f.hx, &f.hy, &f.hz, &f.hp, &f.cooldown})
      for (double x : *v) mix(q(x));
    for (std::uint8_t a : f.alive) mix(a);
    for (int s = 0; s < kSides; ++s) {
      mix(f.im_cell[s]);
      for (double x : f.im_target[s]) mix(q(x));
    }
  }
  for (const Shot& s : r.shots) mix(s.tick), mix(s.shooter), mix(s.target), mix(q(s.damage));
  for (const Death& d : r.deaths) mix(d.tick), mix(d.unit);
  return h;
}

// A file of version 1's writer (micro3d before side labels: `micro3d
// simulate --scenario random --seed 1 --ticks 20 --record`) still reads, its
// sides without labels and a member-less metadata.
TEST(ReplayFormat, VersionOneFilesStillRead) {
  const Replay r = load_replay(MICRO3D_TEST_DATA_DIR "/replay-v1.m3r");
  // What version 2's reader decoded from it, before version 3.
  EXPECT_EQ(frames_digest(r), 0xf74d3dfc0521c78cull);
  EXPECT_EQ(r.meta.scenario, "random");
  EXPECT_EQ(r.meta.seed, 1u);
  EXPECT_EQ(r.frames.size(), 21u);
  for (int side = 0; side < kSides; ++side) {
    EXPECT_EQ(r.meta.sides[side].controller, "baseline");
    EXPECT_EQ(r.meta.sides[side].label, "");
    EXPECT_EQ(controller_label(r.meta, side), "baseline AI");
  }
  EXPECT_FALSE(r.meta.member.present);
  EXPECT_EQ(side_description(r.meta, 0), "3 FVultures: baseline AI");
  EXPECT_EQ(side_description(r.meta, 1), "30 FZealots: baseline AI");
  EXPECT_EQ(side_composition(r.meta, 1), "30 FZealot");
  EXPECT_EQ(short_side_names(r.meta)[0], "FVultures");
  EXPECT_EQ(short_side_names(r.meta)[1], "FZealots");
}

// A file of version 2's writer (positions predicted as last + D(v): `micro3d
// simulate --scenario vulture-cloud --seed 2 --ticks 150 --params
// configs/controllers/kiting.yaml --record` under the vertical physics of
// the default, then configs/fidelity/; two chunks, shots, a death, units climbing at the climb
// rate) decodes to what version 2's reader decoded.
TEST(ReplayFormat, VersionTwoFilesStillRead) {
  ReplayReader reader(MICRO3D_TEST_DATA_DIR "/replay-v2.m3r");
  EXPECT_EQ(reader.version(), 2u);
  const Replay r = load_replay(MICRO3D_TEST_DATA_DIR "/replay-v2.m3r");
  EXPECT_EQ(r.frames.size(), 151u);
  EXPECT_EQ(r.deaths.size(), 1u);
  EXPECT_EQ(r.meta.sides[0].label, "kiting.yaml");
  EXPECT_EQ(frames_digest(r), 0x646aa46340fd566bull);
}

// The writer writes version 3; its positions follow tracked intervals, so a
// unit climbing 0.2 a tick (51.2 position steps: a phase the grid cannot
// hold, which last + D(v) missed one tick in five) costs after a few ticks
// no more position residuals than one standing still.
TEST(ReplayFormat, VersionThreeTracksAConstantClimb) {
  auto one_unit = [](double climb_per_tick) {
    Replay r = constructed_replay(1, 100);
    r.meta.units = {{0, 0}};
    r.meta.tick_limit = 255;
    r.shots.clear(), r.deaths.clear();
    r.frames.clear();
    for (int t = 0; t < 256; ++t) {
      Frame f;
      f.resize(1);
      f.tick = t;
      f.px[0] = 500.3, f.py[0] = 400.7, f.pz[0] = 10.013 + climb_per_tick * t;
      f.vz[0] = t > 0 ? climb_per_tick / 0.1 : 0;
      f.hx[0] = 1, f.hp[0] = 80, f.alive[0] = 1;
      r.frames.push_back(f);
    }
    r.summary = {255, {1, 0}, {0, 0}, {80, 0}, -1, 0, 1};
    return r;
  };
  const std::string climbing = temp_path("climb.m3r"), standing = temp_path("stand.m3r");
  save_replay(climbing, one_unit(0.2), 256);
  save_replay(standing, one_unit(0), 256);
  EXPECT_EQ(ReplayReader(climbing).version(), 3u);
  const std::vector<std::uint8_t> header = read_bytes(climbing);
  EXPECT_EQ(header[8], 3);
  const Replay back = load_replay(climbing);
  for (int t = 0; t < 256; ++t)
    ASSERT_LE(std::fabs(back.frames[t].pz[0] - (10.013 + 0.2 * t)), 1.0 / 512) << t;
  // The same metadata and events, and a first vz residual of one byte: the
  // rest is the climb's position residuals, a handful while the phase locks.
  const auto extra = static_cast<std::int64_t>(fs::file_size(climbing)) -
                     static_cast<std::int64_t>(fs::file_size(standing));
  EXPECT_LE(extra, 8) << "a climb costs " << extra << " bytes over 255 ticks";
  fs::remove(climbing);
  fs::remove(standing);
}

TEST(ReplayFormat, SidesAreDescribedByUnitsAndController) {
  Replay r = constructed_replay(3, 100);
  r.meta.units = {{0, 0}, {0, 0}, {1, 0}, {1, 1}};
  EXPECT_EQ(side_units(r.meta, 0), "2 Flyers + 1 Walker");
  EXPECT_EQ(side_description(r.meta, 0), "2 Flyers + 1 Walker: kiting.yaml");
  EXPECT_EQ(side_description(r.meta, 1), "1 Walker: baseline AI");
  // A mixed side has no one type to name it by: both keep their names.
  EXPECT_EQ(short_side_names(r.meta)[0], r.meta.sides[0].name);
  EXPECT_EQ(short_side_names(r.meta)[1], r.meta.sides[1].name);
  r.meta.units = {{0, 0}, {0, 1}};  // the same one type on both sides
  EXPECT_EQ(short_side_names(r.meta)[0], r.meta.sides[0].name);
  r.meta.units = {{0, 0}, {1, 1}};
  EXPECT_EQ(short_side_names(r.meta)[0], "Flyers");
  EXPECT_EQ(short_side_names(r.meta)[1], "Walkers");
  r.meta.sides[0].label.clear();
  EXPECT_EQ(controller_label(r.meta, 0), "parameter file");
  r.meta.sides[0].controller = "chromosome";
  EXPECT_EQ(controller_label(r.meta, 0), "evolved chromosome");
}

TEST(ReplayFormat, SeekingGivesTheSameFramesAsReadingInOrder) {
  const Replay original = constructed_replay(250, 120);
  const std::string path = temp_path("seek.m3r");
  save_replay(path, original, 32);
  const Replay all = load_replay(path);
  ReplayReader reader(path);
  EXPECT_EQ(reader.frame_count(), 250);
  EXPECT_EQ(reader.chunk_count(), 8);
  for (int t : {249, 0, 131, 31, 32, 33, 130, 5, 249}) {
    const Frame& f = reader.frame(t);
    EXPECT_EQ(f.tick, t);
    EXPECT_EQ(f.px, all.frames[t].px) << t;
    EXPECT_EQ(f.hp, all.frames[t].hp) << t;
    EXPECT_EQ(f.alive, all.frames[t].alive) << t;
    EXPECT_EQ(f.im_cell, all.frames[t].im_cell) << t;
  }
  EXPECT_THROW(reader.frame(250), std::out_of_range);
  EXPECT_THROW(reader.frame(-1), std::out_of_range);
  fs::remove(path);
}

TEST(ReplayFormat, ChunkSizeDoesNotChangeWhatIsRead) {
  const Replay original = constructed_replay(100, 50);
  const std::string a = temp_path("chunk1.m3r"), b = temp_path("chunk256.m3r");
  save_replay(a, original, 1);
  save_replay(b, original, 256);
  const Replay ra = load_replay(a), rb = load_replay(b);
  ASSERT_EQ(ra.frames.size(), rb.frames.size());
  for (std::size_t t = 0; t < ra.frames.size(); ++t) {
    EXPECT_EQ(ra.frames[t].px, rb.frames[t].px);
    EXPECT_EQ(ra.frames[t].vy, rb.frames[t].vy);
    EXPECT_EQ(ra.frames[t].cooldown, rb.frames[t].cooldown);
  }
  // Key frames cost: one chunk per frame is the larger file.
  EXPECT_GT(fs::file_size(a), fs::file_size(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(ReplayFormat, WritingStreamsAndAppearsOnlyWhenFinished) {
  const Replay original = constructed_replay(400, 500);
  const std::string path = temp_path("stream.m3r");
  const fs::path dir = fs::path(path).parent_path();
  auto leftovers = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
      n += e.path().filename().string().rfind(fs::path(path).filename().string(), 0) == 0;
    return n;
  };
  {
    ReplayWriter writer(path, original.meta, 64);
    std::uint64_t before = writer.bytes_written();
    for (int t = 0; t < 200; ++t) writer.add_frame(original.frames[t], {}, {});
    // Full chunks are already on disk: memory holds at most one chunk.
    EXPECT_GT(writer.bytes_written(), before + 1000);
    EXPECT_FALSE(fs::exists(path));
  }
  // Destroyed unfinished: neither the file nor its temporary remains.
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(leftovers(), 0);
  save_replay(path, original);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(leftovers(), 1);
  fs::remove(path);
}

TEST(ReplayFormat, WriterRejectsInconsistentEvents) {
  Replay r = constructed_replay(30, 20);
  const std::string path = temp_path("bad_events.m3r");
  r.deaths.clear();  // the walker's alive flag drops without a death
  EXPECT_THROW(save_replay(path, r), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST(ReplayFormat, WastedShotsAtDeadUnitsRoundTripButDamageToThemIsRejected) {
  // weapons.targeting closest-ever fires at a record holder that may have
  // died: the shot is recorded and takes nothing off.
  Replay r = constructed_replay(30, 20);
  r.shots.push_back({22, 0, 2, 0.0});
  const std::string path = temp_path("wasted_shot.m3r");
  save_replay(path, r);
  const Replay back = load_replay(path);
  ASSERT_FALSE(back.shots.empty());
  EXPECT_EQ(back.shots.back().tick, 22);
  EXPECT_EQ(back.shots.back().target, 2);
  EXPECT_EQ(back.shots.back().damage, 0.0);
  fs::remove(path);
  r.shots.back().damage = 5;
  EXPECT_THROW(save_replay(path, r), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

// A small replay for the damage tests: 3 units, 24 frames, a death.
std::vector<std::uint8_t> small_replay_bytes() {
  const std::string path = temp_path("small.m3r");
  save_replay(path, constructed_replay(24, 11), 8);
  auto bytes = read_bytes(path);
  fs::remove(path);
  return bytes;
}

// Reads the file whole; returns the error, or "" if it read.
std::string read_error(const std::string& path) {
  try {
    load_replay(path);
    return "";
  } catch (const ReplayError& e) {
    return e.what();
  }
}

TEST(ReplayDamage, EveryTruncationIsReportedWithItsFileAndOffset) {
  const auto bytes = small_replay_bytes();
  ASSERT_GT(bytes.size(), 300u);
  const std::string path = temp_path("truncated.m3r");
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    write_bytes(path, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + n));
    const std::string e = read_error(path);
    ASSERT_FALSE(e.empty()) << "a file cut to " << n << " bytes read as valid";
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find("byte offset"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  fs::remove(path);
}

TEST(ReplayDamage, EverySingleBitFlipIsDetected) {
  const auto bytes = small_replay_bytes();
  const std::string path = temp_path("flipped.m3r");
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    for (int bit = 0; bit < 8; ++bit) {
      auto damaged = bytes;
      damaged[k] ^= static_cast<std::uint8_t>(1 << bit);
      write_bytes(path, damaged);
      const std::string e = read_error(path);
      ASSERT_FALSE(e.empty()) << "flipping bit " << bit << " of byte " << k << " went unnoticed";
      EXPECT_NE(e.find("byte offset"), std::string::npos) << e;
    }
  }
  fs::remove(path);
}

TEST(ReplayDamage, RandomOverwritesNeverCrashOrPass) {
  const auto bytes = small_replay_bytes();
  const std::string path = temp_path("garbage.m3r");
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    auto damaged = bytes;
    const std::size_t at = rng() % damaged.size();
    const std::size_t len = 1 + rng() % 16;
    for (std::size_t k = at; k < std::min(damaged.size(), at + len); ++k)
      damaged[k] = static_cast<std::uint8_t>(rng());
    if (damaged == bytes) continue;
    write_bytes(path, damaged);
    EXPECT_FALSE(read_error(path).empty()) << "overwrite at " << at;
  }
  fs::remove(path);
}

TEST(ReplayDamage, ForeignAndMissingFilesAreNamed) {
  const std::string path = temp_path("foreign.m3r");
  write_bytes(path, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 0});
  EXPECT_NE(read_error(path).find("not a micro3d replay"), std::string::npos);
  write_bytes(path, {});
  EXPECT_NE(read_error(path).find("not a micro3d replay"), std::string::npos);
  auto bytes = small_replay_bytes();
  bytes[8] = 9;  // version 9, header checksum fixed up below
  {
    std::uint32_t crc = crc32(std::span(bytes).first(12));
    for (int k = 0; k < 4; ++k) bytes[12 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
  }
  write_bytes(path, bytes);
  EXPECT_NE(read_error(path).find("unsupported replay version 9"), std::string::npos)
      << read_error(path);
  fs::remove(path);
  EXPECT_NE(read_error(path).find("cannot open"), std::string::npos);
  EXPECT_NE(read_error(fs::temp_directory_path().string()).find("is a directory"),
            std::string::npos);
}

TEST(ReplayCodec, Crc32MatchesTheStandardCheckValue) {
  const std::string text = "123456789";
  EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())),
            0xCBF43926u);
}

TEST(ReplayCodec, VarintsRoundTripAtTheirLimits) {
  ByteWriter w;
  const std::int64_t values[] = {0,   1,         -1,           63,        -64,      64,
                                 -65, 1ll << 40, -(1ll << 52), INT64_MAX, INT64_MIN};
  for (std::int64_t v : values) w.svarint(v);
  w.varint(UINT64_MAX);
  const std::string name = "mem";
  ByteReader r(w.bytes(), 0, name);
  for (std::int64_t v : values) EXPECT_EQ(r.svarint(), v);
  EXPECT_EQ(r.varint(), UINT64_MAX);
  EXPECT_TRUE(r.at_end());
  const std::vector<std::uint8_t> overlong(11, 0x80);
  ByteReader bad(overlong, 100, name);
  EXPECT_THROW(bad.varint(), ReplayError);
}

}  // namespace
}  // namespace micro3d::replay
