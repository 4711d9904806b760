// pvr: the renderer's command line. Parsing only; the work is in libpvr.
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "pvr/core/error.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/regular/render_job.hpp"

namespace {

std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 1 || h < 1) {
    throw pvr::InputError("--size: expected WxH with positive integers, found '" + text + "'");
  }
  return {w, h};
}

glm::dvec3 parse_vector(const std::string& text, const std::string& option) {
  double v[3];
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &extra) != 3) {
    throw pvr::InputError(option + ": expected X,Y,Z, found '" + text + "'");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PVR: parallel volume renderer"};
  app.require_subcommand(1);

  pvr::RenderJob job;
  std::string size = "512x512", presence = "on", exp = "exact", shading = "none";
  std::vector<std::string> rotate;
  std::string eye, center = "0,0,0", up = "0,1,0";
  double fov = 0;
  CLI::App* render = app.add_subcommand("render", "Render a regular volume to image files");
  render->add_option("dataset", job.dataset, "Volume file (.slc .nrrd .nhdr .mhd .mha .vtk) or gen:blobs:SIZE")->required();
  render->add_option("--tf", job.tf, "Transfer function file, or an inline list \"{s r g b o} ...\"")->required();
  render->add_option("--size", size, "Image size WxH")->capture_default_str();
  render->add_option("--out", job.out_pattern, "Output path, printf-style frame number (out/f%03d.png); .png or .exr")->required();
  render->add_option("--rotate", rotate, "Rotation axis and frames: X,Y,Z S,E:N")->expected(2);
  render->add_option("--step", job.settings.step, "Sample step in voxels")->capture_default_str();
  render->add_option("--presence", presence, "PARC presence acceleration")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  render->add_option("--supervoxel", job.settings.supervoxel, "Supervoxel edge in voxels")->capture_default_str();
  render->add_option("--exp", exp, "Exponential model")->check(CLI::IsMember({"exact", "taylor"}))->capture_default_str();
  render->add_option("--ert", job.settings.ert, "Early ray termination opacity (1 disables)")->capture_default_str();
  render->add_option("--shading", shading, "Shading model")->check(CLI::IsMember({"none", "phong", "phong-sobel"}))->capture_default_str();
  render->add_option("--perspective", fov, "Perspective projection with this vertical field of view (degrees)");
  render->add_option("--zoom", job.camera.zoom, "Magnification (1 frames the volume's bounding sphere)")->capture_default_str();
  render->add_option("--eye", eye, "Look-at view: eye position X,Y,Z (replaces the rotation's view)");
  render->add_option("--center", center, "Look-at view: point looked at")->capture_default_str();
  render->add_option("--up", up, "Look-at view: up direction")->capture_default_str();
  render->add_flag("--reference", job.settings.reference, "High-accuracy reference mode");
  render->add_option("--stats", job.stats_path, "Write per-frame statistics as JSON");
  render->add_flag("--quiet", job.quiet, "No progress line or summary");

  std::string image_a, image_b;
  double max_abs = -1;
  CLI::App* compare = app.add_subcommand("compare", "Compare two images as 8-bit RGB (OpenImageIO)");
  compare->add_option("a", image_a, "First image")->required();
  compare->add_option("b", image_b, "Second image")->required();
  compare->add_option("--max-abs", max_abs, "Fail (exit 1) if any channel differs by more than this (0..1)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "pvr: %s\n", e.what());
    return 2;
  }

  try {
    if (*render) {
      const auto [w, h] = parse_size(size);
      job.width = w;
      job.height = h;
      if (!rotate.empty()) job.rotation = pvr::parse_rotation(rotate[0], rotate[1]);
      job.settings.presence = presence == "on";
      job.settings.exponential = exp == "taylor" ? pvr::ExponentialModel::Taylor : pvr::ExponentialModel::Exact;
      job.settings.shading = shading == "phong"         ? pvr::Shading::Phong
                             : shading == "phong-sobel" ? pvr::Shading::PhongSobel
                                                        : pvr::Shading::None;
      if (render->count("--perspective")) {
        job.camera.projection = pvr::Projection::Perspective;
        job.camera.fov_degrees = fov;
      }
      if (!eye.empty()) {
        job.camera.look_at = pvr::LookAt{parse_vector(eye, "--eye"), parse_vector(center, "--center"),
                                         parse_vector(up, "--up")};
      }
      pvr::run_render_job(job);
      return 0;
    }
    const pvr::ImageDifference d = pvr::compare_rgb8(pvr::read_image(image_a), pvr::read_image(image_b));
    std::printf("max_abs %.6f (%.2f/255) rms %.6f psnr %.2f dB\n", d.max_abs, d.max_abs * 255, d.rms, d.psnr);
    return (max_abs >= 0 && d.max_abs > max_abs) ? 1 : 0;
  } catch (const pvr::InputError& e) {
    std::fprintf(stderr, "pvr: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvr: error: %s\n", e.what());
    return 1;
  }
}
