// phongc render SCENE.json -o IMAGE.png: draws a mesh with the scene's vertex
// and fragment shaders on Vulkan, checks every covered pixel against the
// oracle within its bound, writes the picture (and the raw pixels, and the
// heatmap of the error). One line of verdict; notes on stderr where phongc
// chose something for the user (normals the mesh lacked, the framing).
#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/support.h"
#include "common/atomic_output.h"
#include "common/limits.h"
#include "common/printable.h"
#include "image/heatmap.h"
#include "image/png.h"
#include "load/load.h"
#include "load/read_file.h"
#include "mesh/mesh.h"
#include "pipeline/render_check.h"
#include "values/values.h"

namespace phongc::cli {
namespace {

struct RenderArguments {
  std::string scene;
  std::string output;
  std::string raw;
  std::string diff;
  std::string mesh = "sphere";
  std::string values;
  std::string texture;  // BINDING=IMAGE.png
  std::string filter = "nearest";
  std::string diff_scale{image::name(image::kDefaultDiffScale)};
  std::string fov = "45";  // Degrees, or "auto".
  std::uint32_t width = 256;
  std::uint32_t height = 256;
  DeviceFlags device;
  BuildFlags flags;
};

// The built-in meshes by name, else a file (fitted to the unit sphere).
Result<Mesh> mesh_for(const std::string& name, RenderSettings& settings) {
  if (name == "sphere") return uv_sphere();
  if (name == "floor") return floor_quad();
  settings.fit_to_unit_sphere = true;
  return load_mesh_file(name);
}

// The picture: each covered pixel's colour clamped to [0, 1] and sRGB
// encoded, opaque; the background transparent.
Result<std::string> picture_png(const RenderVerification& r) {
  image::Rgba8 picture(r.width, r.height);
  for (const PixelCheck& p : r.pixels)
    picture.set(static_cast<int>(p.x), static_cast<int>(p.y),
                {image::srgb8(p.color[0]), image::srgb8(p.color[1]), image::srgb8(p.color[2])});
  return image::encode_png(picture.width, picture.height, image::PngColor::Rgba, picture.pixels);
}

// What the heatmap's title says was drawn: the scene's name (else its file's),
// the tier, the mesh's file name (not its folder), the size.
std::vector<std::string> heatmap_title(const Scene& scene, const RenderArguments& args, const RenderVerification& r) {
  const auto file_name = [](const std::string& path) {
    return printable(std::filesystem::path(path).filename().string());
  };
  return {scene.name.empty() ? file_name(args.scene) : printable(scene.name),
          fmt::format("{}{}", name(r.precision), args.flags.uber ? " uber-shader" : ""), file_name(args.mesh),
          fmt::format("{}x{}", r.width, r.height)};
}

Result<std::string> heatmap_png(const RenderVerification& r, std::vector<std::string> title, image::DiffScale scale) {
  image::HeatmapRequest request;
  request.width = r.width;
  request.height = r.height;
  request.scale = scale;
  request.pixels.resize(std::size_t{r.width} * r.height);
  for (const PixelCheck& p : r.pixels) {
    const double value = scale == image::DiffScale::Lsb8Log ? image::display_error_lsb8(p.color, p.reference) : p.ratio;
    request.pixels[std::size_t{p.y} * r.width + p.x] = image::HeatmapPixel{value, !p.inside_bound()};
  }
  request.title = std::move(title);
  auto heatmap = image::error_heatmap(request);
  if (!heatmap) return heatmap.errors();
  return image::encode_png(heatmap->width, heatmap->height, image::PngColor::Rgba, heatmap->pixels);
}

// The raw pixels, covered ones only, in the order of the image's rows.
// Floats are widened to double exactly and printed as the shortest text
// that reads back as the same double, hence the same float.
std::string raw_json(const RenderVerification& r) {
  const auto triple = [](const auto& v) {
    return nlohmann::ordered_json::array({double(v[0]), double(v[1]), double(v[2])});
  };
  nlohmann::ordered_json out;
  out["width"] = r.width;
  out["height"] = r.height;
  out["device"] = r.device;
  out["precision"] = std::string(name(r.precision));
  nlohmann::ordered_json pixels = nlohmann::ordered_json::array();
  for (const PixelCheck& p : r.pixels) {
    nlohmann::ordered_json pixel;
    pixel["x"] = p.x;
    pixel["y"] = p.y;
    pixel["position"] = triple(p.sample.position);
    pixel["normal"] = triple(p.sample.normal);
    if (p.uv) pixel["uv"] = {double((*p.uv)[0]), double((*p.uv)[1])};
    pixel["color"] = triple(p.color);
    pixel["reference"] = triple(p.reference);
    pixels.push_back(std::move(pixel));
  }
  out["pixels"] = std::move(pixels);
  return out.dump() + "\n";
}

// --texture BINDING=IMAGE.png: the image, for the texture the shader
// samples at that binding. (The image's path is returned for the inputs.)
Result<RenderTexture> texture_for(const std::string& argument, const Plan& plan, std::string& path) {
  const auto equals = argument.find('=');
  std::uint32_t binding = 0;
  const char* first = argument.data();
  const auto parsed = std::from_chars(first, first + (equals == std::string::npos ? 0 : equals), binding);
  if (equals == std::string::npos || parsed.ec != std::errc() || parsed.ptr != first + equals)
    return make<diag::Usage>(fmt::format("--texture {}: expected BINDING=IMAGE.png", argument));
  if (!plan.takes_texel() || binding != plan.texture_binding) {
    return make<diag::Usage>(fmt::format(
        "--texture {}: the shader samples no texture at binding {}; allowed: {}", argument, binding,
        plan.takes_texel() ? fmt::format("binding {}", plan.texture_binding) : std::string("no --texture")));
  }
  path = argument.substr(equals + 1);
  auto bytes = load::read_file(path, kMaxTextureFileBytes);
  if (!bytes) return bytes.errors();
  auto decoded = image::decode_png(*bytes, path);
  if (!decoded) return decoded.errors();
  return texture_from_rgba8(decoded->width, decoded->height, decoded->rgba);
}

// --fov: degrees, more than 0 and less than 180, or "auto" (frame_mesh).
std::optional<Diagnostic> set_fov(const std::string& fov, RenderSettings& settings) {
  if (fov == "auto") {
    settings.frame_mesh = true;
    return std::nullopt;
  }
  double degrees = 0;
  const auto parsed = std::from_chars(fov.data(), fov.data() + fov.size(), degrees);
  if (parsed.ec != std::errc() || parsed.ptr != fov.data() + fov.size() || !(degrees > 0 && degrees < 180))
    return make<diag::Usage>(fmt::format("--fov {}: expected degrees, more than 0 and less than 180, or auto", fov));
  settings.vertical_fov_degrees = degrees;
  return std::nullopt;
}

// Notes, not diagnostics: the render is as asked either way (so -Werror has
// nothing to refuse), but the picture depends on what phongc chose.
void print_notes(const Mesh& mesh, const RenderArguments& args, const View& view) {
  if (const std::string_view how = computed_normals_note(mesh.normal_source); !how.empty())
    std::fprintf(stderr, "%s: note: the mesh has no normals: %s\n", printable(mesh.name).c_str(),
                 std::string(how).c_str());
  if (args.fov != "auto") return;
  const std::string text =
      view.framed
          ? fmt::format("--fov auto: {:.3g} degrees frame the mesh from the scene's camera", view.vertical_fov_degrees)
          : fmt::format(
                "--fov auto: the scene's camera is too close to the mesh to frame it from there; "
                "drawn as without it, {:g} degrees from a camera pulled back",
                view.vertical_fov_degrees);
  std::fprintf(stderr, "phongc: note: %s\n", text.c_str());
}

int render(const RenderArguments& args) {
  auto scene = scene_with_values(args.scene, args.values, args.flags.uber);
  if (!scene) return fail(scene.errors());
  auto planned = planned_for(*scene, args.flags);
  if (!planned) return fail(planned.errors());
  const Plan* plan = &planned->plan;
  RenderSettings settings;
  settings.width = args.width;
  settings.height = args.height;
  settings.filter = args.filter == "linear" ? TextureFilter::Linear : TextureFilter::Nearest;
  if (auto error = set_fov(args.fov, settings)) return fail({*error});
  const image::DiffScale diff_scale = image::diff_scale_named(args.diff_scale).value_or(image::kDefaultDiffScale);
  auto mesh = mesh_for(args.mesh, settings);
  if (!mesh) return fail(mesh.errors());
  std::string texture_path;
  if (!args.texture.empty()) {
    auto texture = texture_for(args.texture, *plan, texture_path);
    if (!texture) return fail(texture.errors());
    settings.texture = std::move(*texture);
  }

  auto renderer = args.device.open_renderer();
  if (!renderer) return fail(renderer.errors());
  auto shaders = build_graphics_shaders(*plan, planned->program, args.flags.options(), FragmentVariant::Capture);
  if (!shaders) return fail(shaders.errors());
  auto result = render_and_verify(*scene, *plan, *mesh, settings, **renderer, *shaders);
  report_validation_warnings(**renderer);
  if (!result) return fail(result.errors());

  std::vector<OutputFile> outputs;
  auto picture = picture_png(*result);
  if (!picture) return fail(picture.errors());
  outputs.push_back({args.output, std::move(*picture), "-o"});
  if (!args.raw.empty()) outputs.push_back({args.raw, raw_json(*result), "--raw"});
  if (!args.diff.empty()) {
    auto heatmap = heatmap_png(*result, heatmap_title(*scene, args, *result), diff_scale);
    if (!heatmap) return fail(heatmap.errors());
    outputs.push_back({args.diff, std::move(*heatmap), "--diff"});
  }
  std::vector<std::filesystem::path> inputs{args.scene};
  if (!args.values.empty()) inputs.emplace_back(args.values);
  if (settings.fit_to_unit_sphere) inputs.emplace_back(args.mesh);
  if (!texture_path.empty()) inputs.emplace_back(texture_path);
  if (auto errors = write_outputs(outputs, inputs); !errors.empty()) return fail(errors);

  const RenderVerification& r = *result;
  print_notes(*mesh, args, r.view);
  fmt::print(
      "{} {}: {}x{} {} on \"{}\": {} pixels covered, max abs error {:.3g}, max rel error {:.3g}, worst at "
      "{:.3g} of bound{}\n",
      r.passed() ? "PASS" : "FAIL", printable(args.scene), r.width, r.height, printable(args.mesh), r.device,
      r.pixels.size(), r.bound.max_abs_error, r.bound.max_rel_error, r.bound.worst_bound_ratio,
      r.passed() ? "" : fmt::format(" ({} pixels outside their bound)", r.bound.outside_bound));
  return r.passed() ? kSuccess : kCheckFailed;
}

}  // namespace

void add_render_command(CLI::App& app, int& status) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* command = app.add_subcommand(
      "render", "Draw a mesh with the scene's shaders on Vulkan, check every pixel against the reference, write a PNG");
  add_scene_argument(*command, args->scene);
  command->add_option("-o,--output", args->output, "The picture (PNG, sRGB; the background transparent)")->required();
  command->add_option("--width", args->width, "Image width in pixels")
      ->check(CLI::Range(std::uint32_t{1}, kMaxRenderSide))
      ->capture_default_str();
  command->add_option("--height", args->height, "Image height in pixels")
      ->check(CLI::Range(std::uint32_t{1}, kMaxRenderSide))
      ->capture_default_str();
  command
      ->add_option("--mesh", args->mesh,
                   "sphere (a unit UV sphere at the origin), floor (a square under it, for a grazing view), or a "
                   ".obj, .gltf or .glb file (scaled and moved onto the unit sphere)")
      ->capture_default_str();
  command->add_option("--raw", args->raw, "Every covered pixel's inputs, colour and reference (JSON)");
  command->add_option("--diff", args->diff,
                      "The heatmap: each pixel's error on the --diff-scale, the colour bar beside it, a title, the "
                      "worst pixel ringed, pixels beyond their bound magenta (PNG)");
  command->add_option("--diff-scale", args->diff_scale, "What --diff plots: " + image::diff_scales_described())
      ->check(CLI::IsMember(image::diff_scale_names()))
      ->capture_default_str();
  command
      ->add_option("--fov", args->fov,
                   fmt::format("Vertical field of view in degrees, or auto: the view from the scene's camera "
                               "(whose position the lighting uses; never moved) turned and narrowed until the "
                               "mesh fills the picture, {:g}% of its size to spare on each side",
                               kFrameMargin * 100))
      ->type_name("DEGREES|auto")
      ->capture_default_str();
  command->add_option("--texture", args->texture,
                      "BINDING=IMAGE.png: the texture the shader samples at that binding (each 8-bit channel c as "
                      "c / 255, clamped to the edge); a checkerboard of 8 x 8 distinct texels by default");
  command
      ->add_option("--filter", args->filter,
                   "How the texture is sampled: nearest (the shader receives one texel exactly) or linear "
                   "(bilinear; each pixel judged against the range of colours the device's subTexelPrecisionBits "
                   "allow)")
      ->check(CLI::IsMember({"nearest", "linear"}))
      ->capture_default_str();
  add_values_option(*command, args->values);
  args->device.add_to(*command);
  args->flags.add_to(*command);
  command->callback([args, &status] { status = render(*args); });
}

}  // namespace phongc::cli
