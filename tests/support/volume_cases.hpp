// Campaign cases in the insertion tests: a volume case named as the campaign's manifest names it
// (its seed and `nhmd generate volume-case --param` words), and the one verdict every such
// test asserts on its insertion (success, our own checks, the reference oracles).
#pragma once
#include <cstdint>
#include <string_view>

#include <gtest/gtest.h>

#include "generators/volume_case.hpp"
#include "insert/insert.hpp"

namespace nhmd::test {

/// The spec of `nhmd generate volume-case --seed SEED --param PARAMS`, PARAMS every field as
/// space-separated key=value words ("target=hex tool=tet-ball cells=4,4,7 split=6 ...").
/// Throws std::invalid_argument for a bad word or a field missing.
gen::VolumeCaseSpec volume_case_spec(std::uint64_t seed, std::string_view params);

/// Success where `r` inserted and its output passes check_insertion and reference_check;
/// else the case's command and what failed.
::testing::AssertionResult inserted_and_valid(const gen::VolumeCaseSpec& spec, const gen::VolumeCase& c,
                                              const insert::InsertResult& r);

}  // namespace nhmd::test
