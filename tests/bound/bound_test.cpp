#include "bound/bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "compare/spread.h"
#include "compare/tolerance.h"
#include "graph/lower.h"
#include "support/graph_lookup.h"
#include "support/scenes.h"
#include "values/held.h"

namespace phongc {
namespace {

Scene lit_scene() {
  Scene s = test::one_directional_light();
  s.material.shininess = 12.5;
  s.point_lights.push_back({{1, 2, 3}, {0.01, 0.02, 0.03}, {1, 0.5, 0.25}, {1, 1, 1}});
  return s;
}

double largest(const std::vector<std::array<double, 3>>& bounds) {
  double out = 0;
  for (const auto& b : bounds)
    for (double x : b) out = std::max(out, x);
  return out;
}

double largest_bound(const Scene& scene, AnalysisOptions options, const std::vector<Sample>& samples) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok());
  return largest(error_bounds(*plan, held_by(scene, options.precision), samples));
}

// A scene's plan lowered, with the values it holds and the spread: what the
// graph tests walk and edit.
struct Lowered {
  graph::Program program;
  Scene held;
  std::vector<Sample> samples;
  double bound() const { return largest(error_bounds(program, held, samples)); }
};
Lowered lowered(const Scene& scene, AnalysisOptions options = {}) {
  auto plan = analyse(scene, options);
  EXPECT_TRUE(plan.ok());
  return {graph::lower(*plan), held_by(scene, options.precision), sample_spread(scene)};
}

TEST(Bound, FiniteAndNonNegativeOverTheSpread) {
  const Scene s = lit_scene();
  auto plan = analyse(s);
  ASSERT_TRUE(plan.ok());
  for (const auto& b : error_bounds(*plan, held_by(s, Precision::Fp32), sample_spread(s)))
    for (double x : b) {
      EXPECT_TRUE(std::isfinite(x));
      EXPECT_GE(x, 0);
    }
}

TEST(Bound, OrderedByPrecision) {
  const Scene s = lit_scene();
  const auto samples = sample_spread(s);
  const double half = largest_bound(s, {.precision = Precision::Fp16}, samples);
  const double single = largest_bound(s, {.precision = Precision::Fp32}, samples);
  const double twice = largest_bound(s, {.precision = Precision::Fp64}, samples);
  EXPECT_GT(half, 100 * single);
  EXPECT_GT(single, 1e6 * twice);
}

// In one form: pow's loss near the highlight grows with alpha. (The
// automatic choice turns stable at 128, whose bound scales the vectors'
// errors by |R - V| and is the smaller at 1000.5.)
TEST(Bound, GrowsWithShininess) {
  Scene s = lit_scene();
  const auto samples = sample_spread(s);
  const AnalysisOptions pow{.power = AnalysisOptions::PowerForm::Builtin};
  const double low = largest_bound(s, pow, samples);
  s.material.shininess = 1000.5;
  EXPECT_GT(largest_bound(s, pow, samples), low);
}

TEST(Bound, PlainNormalisationPromisesNothingWhereDotOverflows) {
  const Scene s = lit_scene();
  const std::vector<Sample> huge_normal{{{0, 0, 0}, {0, 0, 1e22f}, {1, 1, 1}}};
  EXPECT_TRUE(std::isinf(largest_bound(s, {.normalize = NormalizeForm::Plain}, huge_normal)));
  EXPECT_TRUE(std::isfinite(largest_bound(s, {.normalize = NormalizeForm::Scaled}, huge_normal)));
}

TEST(Bound, ZeroNormalIsAmbientOnlyAndNearlyExact) {
  const Scene s = lit_scene();
  const std::vector<Sample> zero{{{0.5f, 0, 0}, {0, 0, 0}, {1, 1, 1}}};
  // Only the folded ambient constant's rounding: 4 u of 0.2 * 0.11.
  EXPECT_LE(largest_bound(s, {}, zero), 4 * 0x1p-24 * 0.2 * 0.14);
}

TEST(Bound, IsTheWalkOfTheGraphTheEmitterPrints) {
  const Scene s = lit_scene();
  auto plan = analyse(s);
  ASSERT_TRUE(plan.ok());
  const Lowered walked = lowered(s);
  EXPECT_EQ(error_bounds(*plan, walked.held, walked.samples),
            error_bounds(walked.program, walked.held, walked.samples));
}

// The bound reads what the shader computes, not a model kept beside it:
// narrowing one conversion to binary16 widens it by about u16 / u32.
TEST(Bound, AnEditToAnOperationInTheGraphChangesTheBound) {
  Lowered walked = lowered(lit_scene());
  const double before = walked.bound();
  // u = vec3(v / m) in phongc_normalize, made f16vec3(v / m).
  graph::Program& p = walked.program;
  const graph::ExprId u = test::let_value(p, "phongc_normalize", "u");
  ASSERT_EQ(p.at(u).op, graph::Op::Convert);
  p.exprs[u].width = graph::Width::Binary16;
  EXPECT_GT(walked.bound(), 100 * before);
}

// The stable power's h = |R - V|^2 / 2, rewritten as the cancelling 1 - x
// it replaces: at shininess 10^4 the bound grows by orders of magnitude,
// which is why the analysis takes the stable form there.
TEST(Bound, TheCancellingFormOfHIsBoundedAsLoose) {
  Scene s = lit_scene();
  s.material.shininess = 1e4;
  Lowered walked = lowered(s, {.power = AnalysisOptions::PowerForm::Stable});
  const double stable = walked.bound();
  graph::Program& p = walked.program;
  const graph::ExprId h = test::let_value(p, "phongc_specular", "h");
  const graph::ExprId x = test::find_statement(test::function_named(p, "phongc_specular").body, "x")->value;
  graph::Expr one = p.at(p.at(h).args[0]);  // The literal 0.5, made 1.
  one.number = 1;
  p.exprs.push_back(one);
  graph::Expr x_read;
  x_read.op = graph::Op::Variable;
  x_read.name = "x";
  x_read.width = p.at(x).width;
  p.exprs.push_back(x_read);
  p.exprs[h].op = graph::Op::Sub;
  p.exprs[h].args = {static_cast<graph::ExprId>(p.exprs.size() - 2), static_cast<graph::ExprId>(p.exprs.size() - 1)};
  EXPECT_GT(walked.bound(), 10 * stable);
}

// GLSL has no recursion and lowering makes none; a graph edited into one
// (phongc_normalize calling itself for u) is promised nothing, no finite
// bound where it is called: the walk, which inlines calls, stops instead of
// recursing forever.
TEST(Bound, ARecursiveGraphPromisesNothing) {
  Lowered walked = lowered(lit_scene());
  graph::Program& p = walked.program;
  const graph::ExprId u = test::let_value(p, "phongc_normalize", "u");
  const graph::ExprId quotient = p.at(u).args[0];
  ASSERT_EQ(p.at(quotient).op, graph::Op::Div);
  const auto& functions = p.functions;
  const auto normalize = std::find_if(functions.begin(), functions.end(),
                                      [](const graph::Function& f) { return f.name == "phongc_normalize"; });
  p.exprs[quotient].op = graph::Op::Call;
  p.exprs[quotient].index = static_cast<int>(normalize - functions.begin());
  p.exprs[quotient].args = {p.at(quotient).args[0]};
  const auto bounds = error_bounds(walked.program, walked.held, walked.samples);
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const auto& n = walked.samples[i].normal;
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;  // Ambient only: returned before any normalisation.
    for (double x : bounds[i]) EXPECT_FALSE(std::isfinite(x)) << "sample " << i;
  }
}

// A loop over baked lights computes each light's terms with the operations
// and literals its unrolled block has, in the same order where each kind is
// one group: every bound the same, bit for bit, in every tier, RGB or grey.
TEST(Bound, ALoopOverBakedLightsKeepsEveryBound) {
  Scene grey = test::many_lights(4, 3);
  grey.material.specular = test::scalar(0.25);
  for (auto& l : grey.directional_lights) l.diffuse = l.specular = {0.2, 0.2, 0.2};
  for (auto& l : grey.point_lights) l.diffuse = l.specular = {0.3, 0.3, 0.3};
  for (const Scene& scene : {test::many_lights(4, 3), grey}) {
    const bool is_grey = scene.material.specular.value == grey.material.specular.value;
    for (Precision tier : {Precision::Fp16, Precision::Fp32, Precision::Fp64}) {
      const AnalysisOptions unrolled{.precision = tier};
      AnalysisOptions looped = unrolled;
      looped.baked_form = AnalysisOptions::ListForm::Loop;
      auto plan = analyse(scene, looped);
      ASSERT_TRUE(plan.ok());
      ASSERT_EQ(plan->directional_loops.size() + plan->point_loops.size(), 2u);
      EXPECT_EQ(plan->scalar, is_grey);
      const graph::Program program = graph::lower(*plan);
      const auto& body = program.functions[static_cast<std::size_t>(program.illumination)].body;
      EXPECT_EQ(std::count_if(body.begin(), body.end(),
                              [](const graph::Statement& s) { return s.kind == graph::Statement::Kind::Loop; }),
                2);  // What the walk compares is the loops' walk, not the blocks'.
      const auto samples = sample_spread(scene);
      const Scene held = held_by(scene, tier);
      auto unrolled_plan = analyse(scene, unrolled);
      ASSERT_TRUE(unrolled_plan.ok());
      EXPECT_EQ(error_bounds(*plan, held, samples), error_bounds(*unrolled_plan, held, samples))
          << name(tier) << (is_grey ? " grey" : " RGB");
    }
  }
}

}  // namespace
}  // namespace phongc
