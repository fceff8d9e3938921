#include "analyse/uniform_layout.h"

namespace phongc {
namespace {
std::uint32_t round_up(std::uint32_t x, std::uint32_t to) { return (x + to - 1) / to * to; }
}  // namespace

std::uint32_t UniformLayoutBuilder::place(std::uint32_t alignment, std::uint32_t bytes) {
  const std::uint32_t offset = round_up(end_, alignment);
  end_ = offset + bytes;
  return offset;
}

void UniformLayoutBuilder::scalar(UniformValue value, std::string name, std::string type) {
  UniformMember m{value, std::move(name), std::move(type), 0, 4, 0, 0, {}};
  m.offset = place(4, 4);
  block_.members.push_back(std::move(m));
}

void UniformLayoutBuilder::vec4(UniformValue value, std::string name) {
  UniformMember m{value, std::move(name), "vec4", 0, 16, 0, 0, {}};
  m.offset = place(16, 16);
  block_.members.push_back(std::move(m));
}

void UniformLayoutBuilder::struct_array(UniformValue value, std::string name, std::string type, std::uint32_t count,
                                        const std::vector<std::pair<UniformValue, std::string>>& fields) {
  UniformMember m{value, std::move(name), std::move(type), 0, 0, count, 0, {}};
  for (const auto& [field_value, field_name] : fields) {
    m.fields.push_back({field_value, field_name, "vec4", m.size, 16, 0, 0, {}});
    m.size += 16;
  }
  m.array_stride = round_up(m.size, 16);
  m.offset = place(16, m.array_stride * count);
  block_.members.push_back(std::move(m));
}

UniformBlock UniformLayoutBuilder::finish() const {
  UniformBlock block = block_;
  block.size = round_up(end_, 16);
  return block;
}

}  // namespace phongc
