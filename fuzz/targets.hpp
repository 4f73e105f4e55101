#pragma once
// The fuzz targets' bodies, shared by the libFuzzer programs (fuzz/fuzz_*.cpp, built with
// TMPRL_FUZZ=ON and clang) and by the regression test that replays every saved input in
// test/data/fuzz/ in the ordinary build. Each feeds one input to a loader: a clear LoadError is
// the expected outcome for bad input; anything else (another exception, a crash, a leak, a
// hang) is a finding.
#include <cstddef>
#include <cstdint>

namespace tmprl::fuzz {

/// How an input ended: loaded, or refused with a clear LoadError.
enum class Outcome { Accepted, Rejected };

/// The bytes as a world file (relative paths resolve against worlds/).
Outcome world(const std::uint8_t* data, std::size_t size);
/// The bytes as an experiment config.
Outcome config(const std::uint8_t* data, std::size_t size);
/// The bytes as a map_server map's image (PGM), with a fixed map YAML.
Outcome occupancyMap(const std::uint8_t* data, std::size_t size);

}  // namespace tmprl::fuzz
