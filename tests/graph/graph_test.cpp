#include "graph/lower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "support/graph_lookup.h"
#include "support/scenes.h"

namespace phongc {
namespace {

using graph::Op;
using graph::Width;

Scene with_point_light() {
  Scene s = test::one_directional_light();
  s.point_lights.push_back({{1, 2, 3}, {0, 0, 0}, {1, 0.5, 0.25}, {1, 1, 1}});
  return s;
}

graph::Program lowered(const Scene& scene, AnalysisOptions options = {}) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok());
  return graph::lower(*plan);
}

std::size_t operations_of(const graph::Program& p, const std::string& light, const std::string& term) {
  for (const auto& c : graph::count_operations(p))
    if (c.owner.light == light && c.owner.term == term) return c.operations;
  return 0;
}

TEST(Graph, AnFp16PlanComputesItsGeometryInHalfAndPositionsAndSumsInFloat) {
  const graph::Program p =
      lowered(with_point_light(), {.precision = Precision::Fp16, .mixed = AnalysisOptions::Mixed::None});
  // R = 2 SN N - S: directions and their dot products in binary16.
  EXPECT_EQ(p.at(test::let_value(p, "phongc_specular", "R")).width, Width::Binary16);
  EXPECT_EQ(p.at(test::let_value(p, "phongc_illumination", "SN")).width, Width::Binary16);
  // d = light - position: positions in binary32 (docs/accuracy.md).
  EXPECT_EQ(p.at(test::let_value(p, "phongc_illumination", "d")).width, Width::Binary32);
  // I and its terms in binary32.
  EXPECT_EQ(test::function_named(p, "phongc_illumination").width, Width::Binary32);
  EXPECT_EQ(test::function_named(p, "phongc_normalize").width, Width::Binary16);
}

// Mixed fp16: the half vectors come in, the specular factor is computed in
// float from them, and the exponent stays the half the tier holds.
TEST(Graph, MixedFp16ComputesTheSpecularFactorInFloatFromTheHalfVectors) {
  Scene s = test::one_directional_light();
  s.material.shininess = 1e4;
  const graph::Program p = lowered(s, {.precision = Precision::Fp16});
  const auto& f = test::function_named(p, "phongc_specular");
  EXPECT_EQ(f.width, Width::Binary32);
  for (const auto& parameter : f.parameters) EXPECT_EQ(parameter.width, Width::Binary16) << parameter.name;
  EXPECT_EQ(p.at(test::let_value(p, "phongc_specular", "R")).width, Width::Binary32);
  EXPECT_EQ(p.at(test::let_value(p, "phongc_specular", "h")).width, Width::Binary32);
  EXPECT_EQ(p.width_of(Op::Log1p), Width::Binary32);
  const graph::Program half = lowered(s, {.precision = Precision::Fp16, .mixed = AnalysisOptions::Mixed::None});
  EXPECT_EQ(half.width_of(Op::Log1p), Width::Binary16);
  EXPECT_EQ(half.at(test::let_value(half, "phongc_specular", "R")).width, Width::Binary16);
}

TEST(Graph, Fp64ComputesEverythingInDouble) {
  const graph::Program p = lowered(with_point_light(), {.precision = Precision::Fp64});
  for (const auto& e : p.exprs) {
    if (e.op == Op::SceneValue && !e.scene.baked) continue;  // The block holds fp32; it is widened where used.
    if (e.op == Op::Parameter || e.op == Op::Variable) continue;
    if (e.shape == graph::Shape::Bool) continue;
    EXPECT_EQ(e.width, Width::Binary64) << static_cast<int>(e.op);
  }
}

TEST(Graph, CountsEachLightsOperationsByTerm) {
  const graph::Program p = lowered(test::one_directional_light());
  // max(SN, 0) * constant, then I += it.
  EXPECT_EQ(operations_of(p, "directional light 0", "diffuse"), 3u);
  // x^2 as a chain: R (2 multiplications and a subtraction), x (dot, max),
  // the cut-off's comparison, x2 = x * x; then times the constant, I += it.
  EXPECT_EQ(operations_of(p, "directional light 0", "specular"), 9u);
  EXPECT_EQ(operations_of(p, "directional light 0", "direction"), 1u);  // SN = dot(S, N); S is baked.
  EXPECT_EQ(operations_of(p, "", "ambient"), 0u);                       // A baked constant.
  EXPECT_GT(operations_of(p, "", "normal"), 10u);                       // The scaled normalisation.
}

TEST(Graph, ThePointLightComputesItsSquaredDistanceOnce) {
  Scene scene = with_point_light();
  scene.directional_lights.clear();
  const graph::Program p = lowered(scene, {.precision = Precision::Fp64});
  // fp64 proves lengths in range: S comes from r2, not a second dot(d, d).
  ASSERT_TRUE(test::has_function(p, "phongc_direction"));
  const auto& S = p.at(test::let_value(p, "phongc_illumination", "S"));
  ASSERT_EQ(S.op, Op::Call);
  EXPECT_EQ(p.functions[static_cast<std::size_t>(S.index)].name, "phongc_direction");
  EXPECT_EQ(p.at(S.args[1]).op, Op::Variable);
  EXPECT_EQ(p.at(S.args[1]).name, "r2");
}

// What nothing reads is not computed: dividing by r twice (the stable
// attenuation) with S normalised from d itself leaves r^2 unread.
TEST(Graph, AValueNothingReadsIsNotComputed) {
  Scene scene = with_point_light();
  scene.directional_lights.clear();
  auto plan = analyse(scene);
  ASSERT_TRUE(plan.ok());
  const auto& illumination = [](const graph::Program& p) {
    return test::function_named(p, "phongc_illumination").body;
  };
  EXPECT_NE(test::find_statement(illumination(graph::lower(*plan)), "r2"), nullptr);
  plan->stable_attenuation = true;
  const graph::Program stable = graph::lower(*plan);
  EXPECT_EQ(test::find_statement(illumination(stable), "r2"), nullptr);
  EXPECT_NE(test::find_statement(illumination(stable), "r"), nullptr);
  // Kahan's compensation is read by the sums that update it.
  plan->sum = SumForm::Compensated;
  EXPECT_NE(test::find_statement(illumination(graph::lower(*plan)), "Ic"), nullptr);
}

TEST(Graph, TheLibraryFunctionsFollowFromTheOperations) {
  const Scene s = test::one_directional_light();
  using Power = AnalysisOptions::PowerForm;
  EXPECT_FALSE(lowered(s).uses(Op::Log1p));
  EXPECT_TRUE(lowered(s, {.power = Power::Stable}).uses(Op::Log1p));
  EXPECT_TRUE(lowered(s, {.precision = Precision::Fp64, .power = Power::Builtin}).uses(Op::Pow, Width::Binary64));
  EXPECT_FALSE(lowered(s, {.power = Power::Builtin}).uses(Op::Pow, Width::Binary64));
  EXPECT_FALSE(lowered(s).compensated());
  EXPECT_TRUE(lowered(s, {.sum = SumForm::Compensated}).compensated());
}

TEST(Graph, HoldsOnlyWhatTheSceneCallsFor) {
  Scene s = test::one_directional_light();
  s.material.specular = test::scalar(0);
  const graph::Program p = lowered(s);
  EXPECT_FALSE(test::has_function(p, "phongc_specular"));
  EXPECT_FALSE(test::has_function(p, "phongc_length"));
  EXPECT_EQ(test::find_statement(test::function_named(p, "phongc_illumination").body, "V"), nullptr);
  EXPECT_EQ(test::find_statement(test::function_named(p, "phongc_illumination").body, "r2"), nullptr);
  EXPECT_EQ(operations_of(p, "directional light 0", "specular"), 0u);
}

// The bound runs a two-way return's rest as the rest of its function: every
// return-if is at a function's top level.
TEST(Graph, EveryReturnIfIsAtItsFunctionsTopLevel) {
  std::function<bool(const std::vector<graph::Statement>&)> nested = [&](const std::vector<graph::Statement>& body) {
    for (const auto& s : body)
      for (const auto& inner : s.body)
        if (inner.kind == graph::Statement::Kind::ReturnIf || nested(inner.body)) return true;
    return false;
  };
  for (Precision precision : {Precision::Fp16, Precision::Fp32, Precision::Fp64})
    for (auto power : {AnalysisOptions::PowerForm::Automatic, AnalysisOptions::PowerForm::Stable})
      for (const auto& f : lowered(with_point_light(), {.precision = precision, .power = power}).functions)
        EXPECT_FALSE(nested(f.body)) << f.name;
}

TEST(Graph, EveryExpressionRefersOnlyToEarlierOnes) {
  // The graph is built bottom-up: an operation's operands precede it, so
  // printing and walking it never loop.
  for (Precision precision : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
    const graph::Program p = lowered(with_point_light(), {.precision = precision});
    for (std::size_t id = 0; id < p.exprs.size(); ++id)
      for (graph::ExprId a : p.exprs[id].args) EXPECT_LT(a, id);
  }
}

}  // namespace
}  // namespace phongc
