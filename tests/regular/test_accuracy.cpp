// Every fast mode against the reference mode on neghip, each within the RMS
// bound stated here and in docs/performance.md (RMS over RGB, 8-bit images,
// in units of full scale; 1/255 = 0.0039).
#include <gtest/gtest.h>

#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

struct FastMode {
  const char* name;
  VolumeRenderSettings settings;
  double rms_bound;
};

VolumeRenderSettings with(void (*change)(VolumeRenderSettings&)) {
  VolumeRenderSettings s;
  change(s);
  return s;
}

std::vector<FastMode> fast_modes() {
  return {
      {"default: step 0.5, exact, ert 0.995, k=4", VolumeRenderSettings{}, 2.0 / 255},
      {"ert 0.98", with([](VolumeRenderSettings& s) { s.ert = 0.98; }), 2.0 / 255},
      {"naive (no presence)", with([](VolumeRenderSettings& s) { s.presence = false; }), 2.0 / 255},
      {"step 1", with([](VolumeRenderSettings& s) { s.step = 1.0; }), 3.0 / 255},
      {"step 2", with([](VolumeRenderSettings& s) { s.step = 2.0; }), 6.0 / 255},
      {"step 0.25", with([](VolumeRenderSettings& s) { s.step = 0.25; }), 2.0 / 255},
      {"taylor", with([](VolumeRenderSettings& s) { s.exponential = ExponentialModel::Taylor; }), 3.0 / 255},
      {"ert 0.9", with([](VolumeRenderSettings& s) { s.ert = 0.9; }), 3.5 / 255},
      {"ert off", with([](VolumeRenderSettings& s) { s.ert = 1.0; }), 2.0 / 255},
      {"supervoxel 8", with([](VolumeRenderSettings& s) { s.supervoxel = 8; }), 2.0 / 255},
      {"supervoxel 16", with([](VolumeRenderSettings& s) { s.supervoxel = 16; }), 2.0 / 255},
      // Pre-integrated classification: at each step less error than post-classification's.
      {"preintegrated, step 0.5",
       with([](VolumeRenderSettings& s) { s.classification = Classification::Preintegrated; }), 1.0 / 255},
      {"preintegrated, step 1.5",
       with([](VolumeRenderSettings& s) { s.classification = Classification::Preintegrated, s.step = 1.5; }),
       2.5 / 255},
      {"preintegrated, step 2",
       with([](VolumeRenderSettings& s) { s.classification = Classification::Preintegrated, s.step = 2; }), 3.0 / 255},
  };
}

TEST(Accuracy, FastModesStayWithinTheirBoundsOfTheReference) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  std::vector<CameraSpec> views(2);
  views[1].rotation_axis = {1, 2, 3};
  views[1].rotation_degrees = 130;
  for (Shading shading : {Shading::None, Shading::Phong}) {
    VolumeRenderSettings ref_settings;
    ref_settings.shading = shading;
    ref_settings.reference = true;
    const RayCaster reference(v, tf, ref_settings);
    ASSERT_LE(reference.settings().step, 1.0 / 16);
    for (const CameraSpec& view : views) {
      const Image ref = reference.render(reference.camera(view, 128, 128));
      for (FastMode mode : fast_modes()) {
        mode.settings.shading = shading;
        const RayCaster fast(v, tf, mode.settings);
        const ImageDifference d = compare_rgb8(fast.render(fast.camera(view, 128, 128)), ref);
        EXPECT_LE(d.rms, mode.rms_bound) << mode.name << ", shading " << to_string(shading);
        std::printf("[accuracy] %-40s shading %-5s view %.0f: rms %.2f/255 max %.0f/255\n", mode.name,
                    to_string(shading).c_str(), view.rotation_degrees, d.rms * 255, d.max_abs * 255);
      }
    }
  }
}

}  // namespace
}  // namespace pvr
