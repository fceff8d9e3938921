#pragma once
// Stage 5, optimise and validate: SPIR-V -> SPIR-V with SPIRV-Tools, in
// process. Every module phongc writes or runs has passed the validator.
#include <cstdint>
#include <vector>

#include "common/diagnostic.h"
#include "common/target_env.h"

namespace phongc {

enum class OptimisationLevel {
  None,         // -O0: validate only.
  Performance,  // -O: SPIRV-Tools' performance passes.
  Size,         // -Os: SPIRV-Tools' size passes.
};

// Validates the input, optimises it, and validates the result again, so a
// failure says whether the compiler or the optimiser produced the bad module.
Result<std::vector<std::uint32_t>> optimise_and_validate(const std::vector<std::uint32_t>& spirv,
                                                         OptimisationLevel level,
                                                         TargetEnv env = kDefaultTargetEnv);

// The module as text (spirv-dis), for tests and `--disassemble`.
Result<std::string> disassemble(const std::vector<std::uint32_t>& spirv, TargetEnv env = kDefaultTargetEnv);

}  // namespace phongc
