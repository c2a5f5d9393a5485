// The AFS, the PC2 / MDD / CSV readers and writers, and the memory-mapped reader.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "morphomap/motion/afs.hpp"
#include "morphomap/motion/point_cache.hpp"

namespace morphomap {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto dir =
      fs::temp_directory_path() / ("morphomap_motion_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

AnimationFunctionsSet sample(std::uint32_t points, std::uint32_t frames, std::uint32_t dimension) {
  MotionInfo info;
  info.points = points;
  info.frames = frames;
  info.dimension = dimension;
  info.frame_rate = 24.0;
  AnimationFunctionsSet afs(info);
  auto data = afs.data();
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = 0.25f * float(i) - 1.0f / 3.0f;
  return afs;
}

// The oracle: a PC2 written byte by byte from the specification, not by our writer.
void put_le(std::vector<std::byte>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(std::byte((v >> (8 * i)) & 0xffu));
}
std::vector<std::byte> hand_pc2(std::uint32_t points, std::uint32_t frames,
                                const std::vector<float>& xyz, float start, float rate) {
  std::vector<std::byte> out;
  for (const char c : std::string("POINTCACHE2", 11)) out.push_back(std::byte(c));
  out.push_back(std::byte{0});
  put_le(out, 1);
  put_le(out, points);
  put_le(out, std::bit_cast<std::uint32_t>(start));
  put_le(out, std::bit_cast<std::uint32_t>(rate));
  put_le(out, frames);
  for (const float v : xyz) put_le(out, std::bit_cast<std::uint32_t>(v));
  return out;
}

std::vector<std::byte> file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> b(c.size());
  std::memcpy(b.data(), c.data(), c.size());
  return b;
}
void write_bytes(const fs::path& file, const std::vector<std::byte>& b) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

TEST(Afs, FrameViewPadsUnusedComponentsWithZero) {
  auto afs = sample(3, 2, 2);
  afs.set_point(1, 2, {5.0f, 6.0f, 7.0f});
  const auto frame = afs.frame(1);
  EXPECT_EQ(frame.size(), 3u);
  EXPECT_EQ(frame[2], glm::vec3(5.0f, 6.0f, 0.0f));
  EXPECT_EQ(frame.raw().size(), 6u);
  EXPECT_THROW(afs.frame(2), std::out_of_range);
  afs.set_group({"ends", {2, 0}});
  ASSERT_NE(afs.group("ends"), nullptr);
  EXPECT_EQ(afs.group("ends")->points, (std::vector<std::uint32_t>{0, 2}));
  EXPECT_THROW(afs.set_group({"bad", {3}}), std::invalid_argument);
  EXPECT_THROW(AnimationFunctionsSet(MotionInfo{1, 1, 4, 24.0, 0.0}), std::invalid_argument);
}

TEST(Pc2, HandWrittenBytesReadBack) {
  const std::vector<float> xyz{1, 2, 3, 4, 5, 6, -1, -2, -3, 0.5f, 0.25f, 0.125f};
  const auto bytes = hand_pc2(2, 2, xyz, 12.0f, 0.5f);
  ASSERT_EQ(bytes.size(), 32u + 48u);
  const auto afs = read_pc2(bytes, "hand.pc2", {24.0});
  EXPECT_EQ(afs.points(), 2u);
  EXPECT_EQ(afs.frames(), 2u);
  EXPECT_EQ(afs.dimension(), 3u);
  EXPECT_DOUBLE_EQ(afs.info().frame_rate, 48.0);  // a sample every half frame at 24 fps
  EXPECT_DOUBLE_EQ(afs.info().start_time, 0.5);   // frame 12 at 24 fps
  EXPECT_EQ(afs.frame(0)[1], glm::vec3(4, 5, 6));
  EXPECT_EQ(afs.frame(1)[0], glm::vec3(-1, -2, -3));
  EXPECT_EQ(afs.frame(1)[1], glm::vec3(0.5f, 0.25f, 0.125f));
}

TEST(Pc2, WriterMatchesTheHandWrittenBytes) {
  const auto dir = temp_dir();
  auto afs = sample(3, 4, 3);
  write_pc2(afs, dir / "a.pc2");
  const std::vector<float> xyz(afs.data().begin(), afs.data().end());
  EXPECT_EQ(file_bytes(dir / "a.pc2"), hand_pc2(3, 4, xyz, 0.0f, 1.0f));
  EXPECT_TRUE(std::none_of(
      fs::directory_iterator(dir), fs::directory_iterator(), [](const fs::directory_entry& e) {
        return e.path().filename().string().find(".partial") != std::string::npos;
      }));
}

TEST(Formats, RoundTrips) {
  const auto dir = temp_dir();
  for (const std::uint32_t d : {1u, 2u, 3u}) {
    auto afs = sample(5, 7, d);
    afs.set_start_time(0.5);
    write_csv(afs, dir / "r.csv");
    auto csv = read_motion(dir / "r.csv");
    EXPECT_TRUE(same_motion(afs, csv)) << "csv, dimension " << d;
    write_pc2(afs, dir / "r.pc2");
    write_mdd(afs, dir / "r.mdd");
    for (const char* name : {"r.pc2", "r.mdd"}) {
      const auto back = read_motion(dir / name);
      ASSERT_EQ(back.frames(), 7u);
      EXPECT_EQ(back.dimension(), 3u);
      EXPECT_NEAR(back.info().frame_rate, 24.0, 1e-4) << name;
      EXPECT_NEAR(back.info().start_time, 0.5, 1e-6) << name;
      for (std::uint32_t f = 0; f < 7; ++f)
        for (std::uint32_t p = 0; p < 5; ++p) EXPECT_EQ(back.frame(f)[p], afs.frame(f)[p]) << name;
    }
  }
}

TEST(Formats, TruncationAtEveryPrefixNamesTheOffset) {
  const auto dir = temp_dir();
  const auto afs = sample(2, 3, 3);
  write_pc2(afs, dir / "t.pc2");
  write_mdd(afs, dir / "t.mdd");
  for (const char* name : {"t.pc2", "t.mdd"}) {
    const auto whole = file_bytes(dir / name);
    for (std::size_t n = 0; n < whole.size(); ++n) {
      const std::span<const std::byte> prefix(whole.data(), n);
      try {
        if (name[2] == 'p')
          read_pc2(prefix, name);
        else
          read_mdd(prefix, name);
        ADD_FAILURE() << name << ": a prefix of " << n << " bytes was accepted";
      } catch (const MotionFormatError& e) {
        EXPECT_EQ(e.offset(), n) << e.what();
        EXPECT_NE(std::string(e.what()).find("byte " + std::to_string(n)), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
  }
}

TEST(Formats, TrailingBytesAndWrongCountsAreRefused) {
  auto bytes = hand_pc2(1, 1, {1, 2, 3}, 0, 1);
  bytes.push_back(std::byte{0});
  EXPECT_THROW(read_pc2(bytes, "x.pc2"), MotionFormatError);
  auto negative = hand_pc2(1, 1, {1, 2, 3}, 0, 1);
  negative[16] = std::byte{0xff}, negative[17] = negative[18] = negative[19] = std::byte{0xff};
  try {
    read_pc2(negative, "neg.pc2");
    FAIL();
  } catch (const MotionFormatError& e) {
    EXPECT_EQ(e.offset(), 16u);
  }
  auto version = hand_pc2(1, 1, {1, 2, 3}, 0, 1);
  version[12] = std::byte{2};
  EXPECT_THROW(read_pc2(version, "v.pc2"), MotionFormatError);
}

TEST(Formats, WrongMagicIsRefused) {
  auto bytes = hand_pc2(1, 1, {1, 2, 3}, 0, 1);
  bytes[5] = std::byte{'X'};
  try {
    read_pc2(bytes, "m.pc2");
    FAIL();
  } catch (const MotionFormatError& e) {
    EXPECT_EQ(e.offset(), 0u);
    EXPECT_NE(std::string(e.what()).find("POINTCACHE2"), std::string::npos) << e.what();
  }
}

TEST(Formats, NanAndInfinityAreRefusedWithFrameAndPoint) {
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::infinity()};
  for (const float v : bad) {
    std::vector<float> xyz(2 * 3 * 3, 1.0f);
    xyz[(1 * 3 + 2) * 3 + 1] = v;  // frame 1, point 2, y
    const auto bytes = hand_pc2(3, 2, xyz, 0, 1);
    try {
      read_pc2(bytes, "nan.pc2");
      FAIL();
    } catch (const MotionFormatError& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.offset(), 32u + ((1 * 3 + 2) * 3 + 1) * 4u);
      EXPECT_NE(m.find("frame 1, point 2: y"), std::string::npos) << m;
    }
  }
  try {
    read_csv("frame,point,x,y\n0,0,1,2\n0,1,3,nan\n", "n.csv");
    FAIL();
  } catch (const MotionFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 0, point 1: y is NaN"), std::string::npos)
        << e.what();
  }
  auto afs = sample(2, 2, 3);
  afs.data()[4] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(write_pc2(afs, temp_dir() / "never.pc2"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(temp_dir() / "never.pc2"));
}

TEST(Csv, DimensionFromHeaderAnyOrderAndMissingRows) {
  const auto afs = read_csv("frame,point,x\r\n1,0,3\r\n0,0,1\r\n0,1,2\r\n1,1,4\r\n", "o.csv");
  EXPECT_EQ(afs.dimension(), 1u);
  EXPECT_EQ(afs.frame(1)[0], glm::vec3(3, 0, 0));
  EXPECT_THROW(read_csv("frame,point,x\n0,0,1\n1,1,2\n", "m.csv"), MotionFormatError);
  EXPECT_THROW(read_csv("frame,point,x\n0,0,1\n0,0,2\n", "d.csv"), MotionFormatError);
  EXPECT_THROW(read_csv("frame,pt,x\n", "h.csv"), MotionFormatError);
}

TEST(Mdd, BlenderRestFrameIsSkipped) {
  // Blender writes F times, then F + 1 frames: a rest frame, then the F frames.
  auto be = [](std::vector<std::byte>& out, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) out.push_back(std::byte((v >> (8 * i)) & 0xffu));
  };
  std::vector<std::byte> b;
  be(b, 2);  // frames
  be(b, 1);  // points
  be(b, std::bit_cast<std::uint32_t>(0.0f));
  be(b, std::bit_cast<std::uint32_t>(0.04f));
  for (const float v : {9.f, 9.f, 9.f, 1.f, 2.f, 3.f, 4.f, 5.f, 6.f})
    be(b, std::bit_cast<std::uint32_t>(v));
  const auto afs = read_mdd(b, "blender.mdd");
  EXPECT_EQ(afs.frames(), 2u);
  EXPECT_EQ(afs.frame(0)[0], glm::vec3(1, 2, 3));
  EXPECT_EQ(afs.frame(1)[0], glm::vec3(4, 5, 6));
  EXPECT_NEAR(afs.info().frame_rate, 25.0, 1e-4);
}

TEST(Mapped, SameFramesAsInMemory) {
  const auto dir = temp_dir();
  const auto afs = sample(100, 9, 3);
  write_pc2(afs, dir / "m.pc2");
  write_mdd(afs, dir / "m.mdd");
  for (const char* name : {"m.pc2", "m.mdd"}) {
    const MappedPointCache mapped(dir / name);
    const auto memory = read_motion(dir / name);
    EXPECT_TRUE(same_motion(mapped, memory)) << name;
    // Views of two frames stay valid together.
    const auto first = mapped.frame(0);
    const auto last = mapped.frame(8);
    EXPECT_EQ(first[7], afs.frame(0)[7]);
    EXPECT_EQ(last[99], afs.frame(8)[99]);
  }
  auto bytes = file_bytes(dir / "m.pc2");
  ASSERT_FALSE(bytes.empty());
  bytes.pop_back();
  write_bytes(dir / "short.pc2", bytes);
  EXPECT_THROW(MappedPointCache(dir / "short.pc2"), MotionFormatError);
  const auto opened = open_motion(dir / "m.pc2");
  EXPECT_EQ(opened->frames(), 9u);
}

TEST(Formats, UnknownExtensionIsNamed) {
  try {
    format_from_extension("cache.abc");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cache.abc"), std::string::npos);
  }
}

}  // namespace
}  // namespace morphomap
