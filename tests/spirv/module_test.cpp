#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "compile/compile.h"
#include "spirv/module.h"

namespace phongc {
namespace {

// A compute shader with a double constant (a 64-bit literal, two words), an
// 8-bit storage buffer (an extension at SPIR-V 1.3) and a named entry point.
const std::string kComputeGlsl =
    "#version 450\n"
    "#extension GL_EXT_shader_8bit_storage : require\n"
    "layout(local_size_x = 64) in;\n"
    "layout(std430, set = 0, binding = 0) readonly buffer Bytes { uint8_t bytes[]; };\n"
    "layout(std430, set = 0, binding = 1) writeonly buffer Out { double values[]; };\n"
    "void main() {\n"
    "  uint i = gl_GlobalInvocationID.x;\n"
    "  values[i] = double(uint(bytes[i])) * 1.5lf;\n"
    "}\n";

std::vector<std::uint32_t> compile_compute(TargetEnv env = TargetEnv::Vulkan1_1) {
  auto spirv = compile_glsl(kComputeGlsl, ShaderStage::Compute, env);
  EXPECT_TRUE(spirv.ok()) << (spirv.ok() ? "" : format(spirv.errors()));
  return spirv.ok() ? *spirv : std::vector<std::uint32_t>{};
}

// SPIRV-Tools' disassembler writes one line per instruction without the
// header comment: a count that shares nothing with the reader's callbacks.
std::size_t disassembled_lines(const std::vector<std::uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_6);
  std::string text;
  EXPECT_TRUE(tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_NO_HEADER));
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

const spirv::Instruction* first(const spirv::Module& module, spv::Op opcode) {
  for (const auto& instruction : module.instructions)
    if (instruction.opcode == opcode) return &instruction;
  return nullptr;
}

TEST(SpirvModuleTest, ReadsHeaderCapabilitiesAndExtensions) {
  const auto words = compile_compute();
  const auto module = spirv::read_module(words);
  ASSERT_TRUE(module.ok()) << format(module.errors());
  EXPECT_EQ(module->version, 0x00010300u);  // Vulkan 1.1's SPIR-V.
  EXPECT_EQ(module->id_bound, words[3]);
  EXPECT_EQ(module->generator, words[2]);
  const auto capabilities = module->capabilities();
  EXPECT_EQ(capabilities.front(), spv::Capability::Shader);
  EXPECT_NE(std::find(capabilities.begin(), capabilities.end(), spv::Capability::Float64), capabilities.end());
  EXPECT_NE(std::find(capabilities.begin(), capabilities.end(), spv::Capability::StorageBuffer8BitAccess),
            capabilities.end());
  const auto extensions = module->extensions();
  EXPECT_NE(std::find(extensions.begin(), extensions.end(), "SPV_KHR_8bit_storage"), extensions.end())
      << "8-bit storage is an extension before SPIR-V 1.5";
}

TEST(SpirvModuleTest, InstructionsTileTheModuleAndMatchTheDisassembly) {
  const auto words = compile_compute();
  const auto module = spirv::read_module(words);
  ASSERT_TRUE(module.ok()) << format(module.errors());
  ASSERT_FALSE(module->instructions.empty());
  std::size_t at = 5;  // After the header.
  for (const auto& instruction : module->instructions) {
    ASSERT_EQ(instruction.word_index, at);
    ASSERT_EQ(instruction.words.front() >> 16, instruction.words.size());
    ASSERT_EQ(instruction.words.front() & 0xffffu, static_cast<std::uint32_t>(instruction.opcode));
    ASSERT_TRUE(std::equal(instruction.words.begin(), instruction.words.end(), words.begin() + static_cast<long>(at)));
    at += instruction.words.size();
  }
  EXPECT_EQ(at, words.size());
  EXPECT_EQ(module->instructions.size(), disassembled_lines(words));
}

TEST(SpirvModuleTest, OperandsAsTheGrammarSplitsThem) {
  const auto module = spirv::read_module(compile_compute());
  ASSERT_TRUE(module.ok()) << format(module.errors());
  const spirv::Instruction* entry = first(*module, spv::Op::OpEntryPoint);
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(static_cast<spv::ExecutionModel>(entry->word(0)), spv::ExecutionModel::GLCompute);
  EXPECT_EQ(entry->string(2), "main");
  EXPECT_EQ(entry->words_of(2).size(), 2u) << "\"main\" and its NUL fill two words";
  // The 1.5 as a double: one operand of two words, low word first.
  bool found = false;
  for (const auto& instruction : module->instructions) {
    if (instruction.opcode != spv::Op::OpConstant || instruction.operands.at(2).word_count != 2) continue;
    const auto value = instruction.words_of(2);
    const std::uint64_t bits = value[0] | (static_cast<std::uint64_t>(value[1]) << 32);
    if (bits == 0x3ff8000000000000u) found = true;
  }
  EXPECT_TRUE(found) << "no 64-bit OpConstant 1.5";
  // A struct's member types, one id each.
  const spirv::Instruction* block = first(*module, spv::Op::OpTypeStruct);
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(block->words_from(1).size(), block->words.size() - 2);
  EXPECT_EQ(block->result_id, block->word(0));
}

TEST(SpirvModuleTest, ReadsEveryGeneratedModule) {
  std::size_t read = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(PHONGC_SOURCE_DIR) / "generated")) {
    if (entry.path().extension() != ".spv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::vector<std::uint32_t> words(std::filesystem::file_size(entry.path()) / 4);
    in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
    const auto module = spirv::read_module(words);
    ASSERT_TRUE(module.ok()) << entry.path() << ": " << format(module.errors());
    EXPECT_EQ(module->version, spirv_version(kDefaultTargetEnv)) << entry.path();
    EXPECT_EQ(module->capabilities().front(), spv::Capability::Shader) << entry.path();
    EXPECT_EQ(module->instructions.size(), disassembled_lines(words)) << entry.path();
    ++read;
  }
  EXPECT_GT(read, 0u);
}

std::string errors_of(const Result<spirv::Module>& module) { return module.ok() ? "" : format(module.errors()); }

TEST(SpirvModuleTest, UnreadableModulesAreRefusedWithAReason) {
  const auto empty = spirv::read_module({});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.errors()[0].id, diag::InvalidSpirv::def.id);
  EXPECT_NE(errors_of(empty).find("the module is empty"), std::string::npos) << errors_of(empty);

  auto words = compile_compute();
  auto swapped = words;
  for (auto& w : swapped) w = __builtin_bswap32(w);
  EXPECT_NE(errors_of(spirv::read_module(swapped)).find("byte-swapped"), std::string::npos);
  EXPECT_NE(errors_of(spirv::read_module(std::vector<std::uint32_t>{0xdeadbeef, 0x00010000, 0, 1, 0}))
                .find("not the SPIR-V magic number"),
            std::string::npos);

  // Version words the parser would refuse saying only "unhandled header parse failure".
  const std::vector<std::pair<std::uint32_t, std::string>> misversions{
      {0x00000300, "word 1 (0x00000300) is not a SPIR-V version"},   // Major version 0.
      {0x01010300, "word 1 (0x01010300) is not a SPIR-V version"},   // The high byte set.
      {0x000103ff, "word 1 (0x000103ff) is not a SPIR-V version"}};  // The low byte set.
  for (const auto& [version, expected] : misversions) {
    auto misversioned = words;
    misversioned[1] = version;
    const std::string said = errors_of(spirv::read_module(misversioned));
    EXPECT_NE(said.find(expected), std::string::npos) << said;
  }
  auto future = words;
  future[1] = 0x00010700;
  EXPECT_NE(errors_of(spirv::read_module(future)).find("SPIR-V 1.7 is newer than the SPIR-V 1.6 the reader knows"),
            std::string::npos)
      << errors_of(spirv::read_module(future));

  // An instruction's word count running past the end, at word 5.
  const std::vector<std::uint32_t> overlong{spv::MagicNumber, 0x00010300, 0, 100, 0, 0xffff0011};
  const std::string past_end = errors_of(spirv::read_module(overlong));
  EXPECT_NE(past_end.find("word 5"), std::string::npos) << past_end;

  // A real module cut in the middle of an instruction.
  const auto module = spirv::read_module(words);
  ASSERT_TRUE(module.ok());
  const auto& middle = module->instructions[module->instructions.size() / 2];
  ASSERT_GT(middle.words.size(), 1u);
  words.resize(middle.word_index + 1);
  EXPECT_FALSE(spirv::read_module(words).ok());

  // The caller's refusal, with the reader's reason.
  const auto refused =
      spirv::read_module(overlong, [](const std::string& reason) { return make<diag::ProbeSpirvInvalid>(reason); });
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.errors()[0].id, diag::ProbeSpirvInvalid::def.id);
  EXPECT_NE(errors_of(refused).find("word 5"), std::string::npos) << errors_of(refused);
}

TEST(SpirvModuleTest, VersionText) {
  EXPECT_EQ(spirv::version_text(0x00010300), "1.3");
  EXPECT_EQ(spirv::version_text(0x00010600), "1.6");
}

}  // namespace
}  // namespace phongc
