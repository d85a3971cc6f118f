#include "io/lzf.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "io/io_test_util.h"

namespace foothold {
namespace {

using internal::LzfDecompress;

using test::ExpectParseError;
using test::LzfCompressReference;

std::vector<std::byte> Decompress(const std::vector<std::byte>& block, std::size_t size) {
  std::vector<std::byte> out(size);
  LzfDecompress(block, out);
  return out;
}

std::vector<std::byte> B(std::initializer_list<int> values) {
  std::vector<std::byte> out;
  for (int v : values) out.push_back(static_cast<std::byte>(v));
  return out;
}

TEST(LzfDecompress, LiteralRun) {
  EXPECT_EQ(Decompress(B({2, 'a', 'b', 'c'}), 3), B({'a', 'b', 'c'}));
}

TEST(LzfDecompress, OverlappingBackReferenceIsARun) {
  // Literal 'a', then a back reference of distance 1 and length 5 + 2 = 7 (ctrl 5 << 5).
  EXPECT_EQ(Decompress(B({0, 'a', 5 << 5, 0}), 8), B({'a', 'a', 'a', 'a', 'a', 'a', 'a', 'a'}));
}

TEST(LzfDecompress, LongBackReference) {
  // Literal "xy", then length 7 + 10 + 2 = 19 at distance 2.
  const std::vector<std::byte> out = Decompress(B({1, 'x', 'y', 7 << 5, 10, 1}), 21);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i], static_cast<std::byte>(i % 2 == 0 ? 'x' : 'y'));
  }
}

TEST(LzfDecompress, EmptyBlockIsEmptyOutput) { EXPECT_TRUE(Decompress({}, 0).empty()); }

TEST(LzfDecompress, MatchesReferenceCompressorOnRandomData) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    // Few distinct symbols make long matches; some sizes cross the 8 KiB window.
    const std::size_t max_size = trial % 10 == 0 ? 12000 : 1500;
    const std::size_t size = std::uniform_int_distribution<std::size_t>(0, max_size)(rng);
    const int symbols = std::uniform_int_distribution<int>(1, 256)(rng);
    std::vector<std::byte> data(size);
    for (std::byte& b : data) {
      b = static_cast<std::byte>(std::uniform_int_distribution<int>(0, symbols - 1)(rng));
    }
    if (trial % 3 == 0 && size > 100) {
      std::fill(data.begin() + 10, data.begin() + static_cast<long>(size / 2), std::byte{42});
    }
    const std::vector<std::byte> block = LzfCompressReference(data);
    EXPECT_EQ(Decompress(block, data.size()), data) << "trial " << trial;
  }
}

TEST(LzfDecompress, TruncatedLiteralFails) {
  ExpectParseError(
      [] {
        Decompress(B({5, 'a', 'b'}), 6);
      },
      {"literal run of 6 bytes truncated", "compressed byte 0"});
}

TEST(LzfDecompress, TruncatedBackReferenceFails) {
  ExpectParseError([] { Decompress(B({0, 'a', 1 << 5}), 4); }, {"distance truncated"});
  ExpectParseError([] { Decompress(B({0, 'a', 7 << 5}), 40); }, {"length truncated"});
}

TEST(LzfDecompress, BackReferenceBeforeStartFails) {
  ExpectParseError(
      [] {
        Decompress(B({0, 'a', 1 << 5, 1}), 4);
      },
      {"before the start of the output", "compressed byte 2"});
}

TEST(LzfDecompress, OverflowFails) {
  ExpectParseError([] { Decompress(B({2, 'a', 'b', 'c'}), 2); }, {"overflows the output"});
  ExpectParseError([] { Decompress(B({0, 'a', 5 << 5, 0}), 4); }, {"overflows the output"});
}

TEST(LzfDecompress, ShortOutputFails) {
  ExpectParseError(
      [] {
        Decompress(B({2, 'a', 'b', 'c'}), 5);
      },
      {"decompresses to 3 bytes, expected 5"});
}

TEST(LzfDecompress, RandomGarbageNeverCrashes) {
  std::mt19937 rng(11);
  int failures = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::byte> block(std::uniform_int_distribution<std::size_t>(0, 64)(rng));
    for (std::byte& b : block) b = static_cast<std::byte>(rng() & 0xff);
    std::vector<std::byte> out(std::uniform_int_distribution<std::size_t>(0, 256)(rng));
    try {
      LzfDecompress(block, out);
    } catch (const ParseError&) {
      ++failures;
    }
  }
  EXPECT_GT(failures, 1900);  // Almost all garbage is rejected; none may crash (ASan checks).
}

}  // namespace
}  // namespace foothold
