#include "reference/oracle.h"

#include "reference/reference.h"

namespace phongc::reference {

std::vector<std::array<double, 3>> oracle_colors(const Scene& scene, const std::vector<Sample>& samples) {
  const Prepared<OracleReal> prepared(scene);
  std::vector<std::array<double, 3>> colors;
  colors.reserve(samples.size());
  auto widen = [](const std::array<float, 3>& v) {
    return Vec<OracleReal>{OracleReal(v[0]), OracleReal(v[1]), OracleReal(v[2])};
  };
  for (const auto& s : samples) {
    const Vec<OracleReal> c = shade(prepared, widen(s.position), widen(s.normal), widen(s.color));
    // cpp_bin_float's conversion rounds once, to nearest, ties to even
    // (tests/reference/oracle_test.cpp checks the ties).
    colors.push_back({c[0].convert_to<double>(), c[1].convert_to<double>(), c[2].convert_to<double>()});
  }
  return colors;
}

}  // namespace phongc::reference
