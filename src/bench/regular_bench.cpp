// pvr-bench regular: the regular-grid benchmarks behind docs/performance.md.
// Every comparison is measured side by side: for each view, every
// configuration renders in turn, so a noisy neighbour slows all of them alike;
// figures are medians over views and repetitions.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <CLI/CLI.hpp>

#include "pvr/core/error.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"

namespace {

using namespace pvr;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<CameraSpec> rotation_views(int count) {
  std::vector<CameraSpec> views;
  for (int i = 0; i < count; ++i) {
    CameraSpec s;
    s.rotation_axis = {0.3, 1, 0.1};
    s.rotation_degrees = 360.0 * i / count;
    views.push_back(s);
  }
  return views;
}

struct Measured {
  std::vector<double> ms;
  std::uint64_t samples = 0, rays = 0, full = 0, supervoxels = 0, frames = 0;
  void add(const VolumeFrameStats& s) {
    ms.push_back(s.wall_seconds * 1e3);
    samples += s.samples;
    rays += s.rays;
    full = s.full_supervoxels;
    supervoxels = s.supervoxels;
    ++frames;
  }
};

// Renders each view with each caster in turn, `repeats` times.
std::vector<Measured> side_by_side(const std::vector<const RayCaster*>& casters, const std::vector<CameraSpec>& views,
                                   int size, int repeats,
                                   const std::function<void(std::size_t, std::size_t, const Image&)>& each = {}) {
  std::vector<Measured> out(casters.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t v = 0; v < views.size(); ++v) {
      for (std::size_t c = 0; c < casters.size(); ++c) {
        VolumeFrameStats s;
        const Image image = casters[c]->render(casters[c]->camera(views[v], size, size), &s);
        out[c].add(s);
        if (each && r == 0) each(c, v, image);
      }
    }
  }
  return out;
}

// Files by their name alone (the CSV should not carry this machine's paths).
std::string display_name(const std::string& spec) {
  return spec.rfind("gen:", 0) == 0 ? spec : std::filesystem::path(spec).filename().string();
}

std::ofstream open_csv(const std::string& dir, const std::string& name, const std::string& header) {
  std::ofstream out(dir + "/" + name);
  if (!out) throw Error("cannot write " + dir + "/" + name);
  out << header << '\n';
  std::printf("writing %s/%s\n", dir.c_str(), name.c_str());
  return out;
}

struct BenchDataset {
  std::string spec, tf_path;
  int views, repeats;
};

// Figure 12: PARC against naive under light, medium and heavy shading.
void parc_vs_naive(const std::string& dir, const std::vector<BenchDataset>& datasets, int image_size) {
  auto csv =
      open_csv(dir, "regular_parc_vs_naive.csv",
               "dataset,dims,image,shading,mode,median_ms,samples_per_frame,samples_per_s,full_fraction,speedup");
  for (const auto& [spec, tf_path, views_count, repeats] : datasets) {
    const Volume volume = read_volume(spec);
    const TransferFunction tf = TransferFunction::read_file(tf_path);
    const std::string dims =
        std::to_string(volume.dims.x) + "x" + std::to_string(volume.dims.y) + "x" + std::to_string(volume.dims.z);
    for (Shading shading : {Shading::None, Shading::Phong, Shading::PhongSobel}) {
      VolumeRenderSettings parc, naive;
      parc.shading = naive.shading = shading;
      naive.presence = false;
      const RayCaster a(volume, tf, parc), b(volume, tf, naive);
      const std::vector<Measured> m = side_by_side({&a, &b}, rotation_views(views_count), image_size, repeats);
      const double speedup = median(m[1].ms) / median(m[0].ms);
      for (int i = 0; i < 2; ++i) {
        const double ms = median(m[i].ms);
        const double spf = double(m[i].samples) / m[i].frames;
        csv << display_name(spec) << ',' << dims << ',' << image_size << ',' << to_string(shading) << ','
            << (i ? "naive" : "parc") << ',' << ms << ',' << spf << ',' << spf / (ms * 1e-3) << ','
            << double(m[i].full) / m[i].supervoxels << ',' << (i ? 1.0 : speedup) << '\n';
      }
      std::printf("%-16s %-12s parc %8.1f ms  naive %8.1f ms  speedup %.2f  samples %.2fx\n",
                  display_name(spec).c_str(), to_string(shading).c_str(), median(m[0].ms), median(m[1].ms), speedup,
                  double(m[1].samples) / double(std::max<std::uint64_t>(1, m[0].samples)));
      std::fflush(stdout);
    }
  }
}

// Every knob against the reference: step x classification x exponential x ert x supervoxel size.
void tradeoff(const std::string& dir, const std::string& spec, const std::string& tf_path, int image_size,
              int views_count, int repeats, bool quick) {
  const Volume volume = read_volume(spec);
  const TransferFunction tf = TransferFunction::read_file(tf_path);
  const std::vector<CameraSpec> views = rotation_views(views_count);
  VolumeRenderSettings ref_settings;
  ref_settings.reference = true;
  const RayCaster reference(volume, tf, ref_settings);
  std::vector<Image> refs;
  std::vector<double> ref_ms;
  for (const CameraSpec& v : views) {
    VolumeFrameStats s;
    refs.push_back(reference.render(reference.camera(v, image_size, image_size), &s));
    ref_ms.push_back(s.wall_seconds * 1e3);
  }
  std::printf("reference (step %.4f, double, exact, no ert, no presence): %.0f ms/frame\n", reference.settings().step,
              median(ref_ms));
  auto csv = open_csv(
      dir, "regular_tradeoff.csv",
      "step,classification,exponential,ert,supervoxel,median_ms,rms_255,psnr_db,max_abs_255,samples_per_frame");
  csv << reference.settings().step << ",reference,reference,1,0," << median(ref_ms) << ",0,inf,0,0\n";
  const std::vector<double> steps =
      quick ? std::vector<double>{0.5, 1.0} : std::vector<double>{0.25, 0.5, 1.0, 1.5, 2.0};
  const std::vector<double> erts = quick ? std::vector<double>{0.995} : std::vector<double>{0.9, 0.98, 0.995, 1.0};
  const std::vector<int> ks = quick ? std::vector<int>{4} : std::vector<int>{2, 4, 8};
  for (double step : steps) {
    // One row of casters per step, measured side by side.
    std::vector<VolumeRenderSettings> settings;
    for (ExponentialModel e : {ExponentialModel::Exact, ExponentialModel::Taylor})
      for (double ert : erts)
        for (int k : ks) {
          VolumeRenderSettings s;
          s.step = step;
          s.exponential = e;
          s.ert = ert;
          s.supervoxel = k;
          settings.push_back(s);
        }
    // Pre-integrated: exact by construction; the ERT and supervoxel knobs act as above.
    for (double ert : erts) {
      VolumeRenderSettings s;
      s.step = step;
      s.classification = Classification::Preintegrated;
      s.ert = ert;
      settings.push_back(s);
    }
    std::vector<std::unique_ptr<RayCaster>> casters;
    std::vector<const RayCaster*> pointers;
    for (const VolumeRenderSettings& s : settings) {
      casters.push_back(std::make_unique<RayCaster>(volume, tf, s));
      pointers.push_back(casters.back().get());
    }
    std::vector<std::vector<double>> rms(settings.size()), psnr(settings.size()), max_abs(settings.size());
    const std::vector<Measured> m =
        side_by_side(pointers, views, image_size, repeats, [&](std::size_t c, std::size_t v, const Image& image) {
          const ImageDifference d = compare_rgb8(image, refs[v]);
          rms[c].push_back(d.rms * 255);
          psnr[c].push_back(d.psnr);
          max_abs[c].push_back(d.max_abs * 255);
        });
    for (std::size_t c = 0; c < settings.size(); ++c) {
      const VolumeRenderSettings& s = settings[c];
      csv << s.step << ',' << to_string(s.classification) << ',' << to_string(s.exponential) << ',' << s.ert << ','
          << s.supervoxel << ',' << median(m[c].ms) << ',' << median(rms[c]) << ',' << median(psnr[c]) << ','
          << *std::max_element(max_abs[c].begin(), max_abs[c].end()) << ',' << double(m[c].samples) / m[c].frames
          << '\n';
      std::printf("step %-5g %-13s %-6s ert %-5g k %-2d %7.1f ms  rms %5.2f/255\n", s.step,
                  to_string(s.classification).c_str(), to_string(s.exponential).c_str(), s.ert, s.supervoxel,
                  median(m[c].ms), median(rms[c]));
    }
    std::fflush(stdout);
  }
}

// Bytes per voxel: the volume as stored plus the PARC grid and the table.
void memory(const std::string& dir, const std::vector<BenchDataset>& datasets) {
  auto csv = open_csv(dir, "regular_memory.csv",
                      "dataset,voxel_type,voxels,supervoxel,volume_bytes,acceleration_bytes,bytes_per_voxel");
  for (const auto& [spec, tf_path, views, repeats] : datasets) {
    const Volume volume = read_volume(spec);
    const TransferFunction tf = TransferFunction::read_file(tf_path);
    for (int k : {2, 4, 8, 16}) {
      VolumeRenderSettings s;
      s.supervoxel = k;
      const RayCaster caster(volume, tf, s);
      csv << display_name(spec) << ',' << voxel_type_name(volume.type) << ',' << volume.voxel_count() << ',' << k << ','
          << volume.bytes() << ',' << caster.bytes() << ','
          << double(volume.bytes() + caster.bytes()) / volume.voxel_count() << '\n';
    }
  }
}

// The voxels as stored (little-endian raw, as this machine is) and their layout as JSON.
void export_raw(const std::string& spec, const std::string& path) {
  if (path.empty()) throw InputError("--export needs --to FILE");
  const Volume v = read_volume(spec);
  std::ofstream out(path, std::ios::binary);
  v.visit([&](const auto* voxels) { out.write(reinterpret_cast<const char*>(voxels), std::streamsize(v.bytes())); });
  if (!out) throw Error("cannot write " + path);
  std::printf(
      "{\"dims\": [%d, %d, %d], \"spacing\": [%.17g, %.17g, %.17g], \"type\": \"%s\", \"range\": [%.9g, %.9g]}\n",
      v.dims.x, v.dims.y, v.dims.z, v.spacing.x, v.spacing.y, v.spacing.z, voxel_type_name(v.type).c_str(),
      double(v.min_value), double(v.max_value));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PVR benchmarks (regular grids)"};
  std::string out_dir = "docs/bench", data_dir = "../shared/data", source_dir = ".";
  bool quick = false;
  int large = 512;
  app.add_option("--out-dir", out_dir, "Where CSV files go")->capture_default_str();
  app.add_option("--data", data_dir, "The shared datasets folder")->capture_default_str();
  app.add_option("--source", source_dir, "The project's source tree (for data/tf)")->capture_default_str();
  app.add_option("--large", large, "Edge of the generated large volume")->capture_default_str();
  app.add_flag("--quick", quick, "A small, fast subset (for a smoke run)");
  std::string export_spec, export_to;
  app.add_option("--export", export_spec,
                 "Write this volume's voxels (as stored, little-endian raw) to --to, "
                 "its layout as JSON on stdout (for the peers' benchmarks), and exit");
  app.add_option("--to", export_to, "Where --export writes");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!export_spec.empty()) {
      export_raw(export_spec, export_to);
      return 0;
    }
    std::filesystem::create_directories(out_dir);
    const std::string neghip = data_dir + "/volumes/neghip.slc", neghip_tf = source_dir + "/data/tf/neghip.tf";
    const std::string blobs = "gen:blobs:" + std::to_string(quick ? 128 : large),
                      blobs_tf = source_dir + "/data/tf/blobs.tf";
    // The large volume gets fewer views: its naive render is slow.
    const std::vector<BenchDataset> datasets = {{neghip, neghip_tf, quick ? 2 : 8, quick ? 1 : 3},
                                                {blobs, blobs_tf, quick ? 1 : 3, 1}};
    parc_vs_naive(out_dir, datasets, 512);
    tradeoff(out_dir, neghip, neghip_tf, 512, quick ? 1 : 2, quick ? 1 : 3, quick);
    memory(out_dir, datasets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvr-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
