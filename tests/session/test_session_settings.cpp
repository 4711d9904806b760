// A session's `set` options and `tin` requests (session/session_settings,
// session/tin_request): what each option sets, the options two kinds of data
// share, the clusters and groups, all-or-nothing sets, and Tcl-style refusals.
#include <gtest/gtest.h>

#include "pvr/session/session_settings.hpp"
#include "pvr/session/tin_request.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

SessionSettings with(const OptionList& options) {
  SessionSettings s;
  apply_session_options(s, options);
  return s;
}

std::string refusal(const OptionList& options) {
  SessionSettings s;
  try {
    apply_session_options(s, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SessionSettings, EveryOptionIsListedSortedWithItsHelp) {
  const auto& options = session_options();
  ASSERT_GE(options.size(), 30u);
  for (std::size_t i = 0; i < options.size(); ++i) {
    EXPECT_EQ(options[i].name[0], '-') << options[i].name;
    EXPECT_GT(std::string(options[i].help).size(), 5u) << options[i].name;
    if (i > 0) {
      EXPECT_LT(std::string(options[i - 1].name), std::string(options[i].name));
    }
  }
  const std::string bad = refusal({{"-bogus", "1"}});
  EXPECT_EQ(bad.rfind("bad option \"-bogus\": must be -array, -balance, ", 0), 0u) << bad;
  EXPECT_NE(bad.find(", or -zoom"), std::string::npos) << bad;
}

TEST(SessionSettings, EachKnobSetsItsCastersValue) {
  const SessionSettings s = with({{"-step", "0.25"},
                                  {"-supervoxel", "8"},
                                  {"-exp", "taylor"},
                                  {"-shading", "phong"},
                                  {"-presence", "off"},
                                  {"-ray-packets", "off"},
                                  {"-voxels", "u16"},
                                  {"-integration", "midpoint"},
                                  {"-order", "tree"},
                                  {"-slices", "sweep"},
                                  {"-threads", "3"},
                                  {"-unit-length", "0.5"},
                                  {"-imagesz", "40,30"},
                                  {"-zoom", "2"},
                                  {"-perspective", "30"},
                                  {"-tokens", "5"},
                                  {"-frames-in-flight", "7"},
                                  {"-memory-cap", "2"},
                                  {"-compositing", "binary-swap"},
                                  {"-nodes", "9"},
                                  {"-encoding", "raw"},
                                  {"-balance-supervoxel", "3"},
                                  {"-q", " grid.q "},
                                  {"-field", "pressure"},
                                  {"-stride", "2"},
                                  {"-array", " density "}});
  EXPECT_EQ(s.job.settings.step, 0.25);
  EXPECT_EQ(s.job.settings.supervoxel, 8);
  EXPECT_EQ(s.job.settings.exponential, ExponentialModel::Taylor);
  EXPECT_EQ(s.job.settings.shading, Shading::Phong);
  EXPECT_FALSE(s.job.settings.presence);
  EXPECT_FALSE(s.job.settings.ray_packets);
  EXPECT_EQ(s.job.settings.voxels, VoxelPrecision::UInt16);
  EXPECT_EQ(s.mesh.render.integration, SegmentIntegration::Midpoint);
  EXPECT_EQ(s.mesh.render.order, DepthOrder::Tree);
  EXPECT_EQ(s.mesh.render.slices, SliceUpdate::Sweep);
  EXPECT_EQ(s.mesh.render.threads, 3);
  EXPECT_EQ(s.mesh.render.unit_length, 0.5);
  EXPECT_EQ(s.job.width, 40);
  EXPECT_EQ(s.job.height, 30);
  EXPECT_EQ(s.job.camera.zoom, 2.0);
  EXPECT_EQ(s.job.camera.projection, Projection::Perspective);
  EXPECT_EQ(s.job.camera.fov_degrees, 30.0);
  EXPECT_EQ(s.pipeline.tokens, 5);
  EXPECT_EQ(s.pipeline.frames_in_flight, 7);
  EXPECT_EQ(s.pipeline.memory_cap_bytes, 2u * 1024 * 1024);
  EXPECT_EQ(s.pipeline.compositing, Compositing::BinarySwap);
  EXPECT_EQ(s.nodes, 9);
  EXPECT_FALSE(s.rle);
  EXPECT_EQ(s.partitioning.supervoxel, 3);
  EXPECT_EQ(s.mesh.source.q_file, "grid.q");
  EXPECT_EQ(s.mesh.source.field, "pressure");
  EXPECT_EQ(s.mesh.source.stride, 2);
  EXPECT_EQ(s.job.array, "density");
  EXPECT_EQ(with({{"-perspective", "30"}, {"-perspective", "0"}}).job.camera.projection, Projection::Orthographic);
}

TEST(SessionSettings, SharedNamesSetBothKindsOrTheOneTheirValueNames) {
  const SessionSettings s = with({{"-ert", "0.5"}, {"-reference", "on"}});
  EXPECT_EQ(s.job.settings.ert, 0.5);
  EXPECT_EQ(s.mesh.render.ert, 0.5);
  EXPECT_TRUE(s.job.settings.reference);
  EXPECT_TRUE(s.mesh.render.reference);
  EXPECT_EQ(with({{"-balance", "naive"}}).partitioning.balance, VolumeBalance::Naive);
  EXPECT_EQ(with({{"-balance", "naive"}}).mesh.balance, MeshBalance::Vertices);
  EXPECT_EQ(with({{"-balance", "work"}}).mesh.balance, MeshBalance::Work);
  EXPECT_EQ(with({{"-balance", "work"}}).partitioning.balance, VolumeBalance::Content);
  EXPECT_EQ(refusal({{"-balance", "fair"}}), "-balance: bad value \"fair\": must be content, naive, vertices, or work");
  EXPECT_NE(refusal({{"-ert", "1.5"}}).find("-ert"), std::string::npos);
}

TEST(SessionSettings, RefusalsReadLikeTcl) {
  EXPECT_EQ(refusal({{"-imagesz", "12"}}), "-imagesz: expected X,Y with integers in 1..16384 but got \"12\"");
  EXPECT_EQ(refusal({{"-ray-packets", "maybe"}}), "-ray-packets: bad value \"maybe\": must be on or off");
  EXPECT_EQ(refusal({{"-encoding", "png"}}), "-encoding: bad value \"png\": must be rle or raw");
  EXPECT_EQ(refusal({{"-step", "abc"}}),
            "expected a positive number of voxels (at most 1000) for -step but got \"abc\"");
  EXPECT_EQ(refusal({{"-supervoxel", "0"}}),
            "expected a supervoxel edge in 1..1024 voxels for -supervoxel but got \"0\"");
  EXPECT_EQ(refusal({{"-eye", "1,2"}}), "expected X,Y,Z for -eye but got \"1,2\"");
  EXPECT_EQ(refusal({{"-dataset", " "}}), "expected a file name or gen:blobs:SIZE for -dataset but got \" \"");
  EXPECT_NE(refusal({{"-tf", "{1 2 3}"}}).find("groups of 5"), std::string::npos);
}

TEST(SessionSettings, ASetIsAllOrNothing) {
  SessionSettings s;
  apply_session_options(s, {{"-step", "0.75"}});
  test::expect_input_error(
      [&] {
        apply_session_options(s, {{"-step", "0.25"}, {"-shading", "toon"}});
      },
      {"-shading", "toon"});
  EXPECT_EQ(s.job.settings.step, 0.75);
  EXPECT_EQ(s.job.settings.shading, Shading::None);
}

TEST(SessionSettings, ClustersGroupsAndClear) {
  SessionSettings s = with({{"-cluster", "r,2"}, {"-group", "0,1"}, {"-cluster", "c,1"}});
  ASSERT_EQ(s.pipeline.clusters.size(), 3u);
  EXPECT_EQ(s.pipeline.clusters[0].group, 0);
  EXPECT_EQ(s.pipeline.clusters[1].group, 1);
  EXPECT_EQ(s.pipeline.clusters[2].kind, ClusterKind::Composite);
  EXPECT_EQ(renderer_ranks(s, 4), 7);  // master, 2 + 2 renderers, a compositor, collector
  EXPECT_EQ(refusal({{"-group", "0"}}), "-group: must follow a -cluster option in the same set command");
  test::expect_input_error([&] { apply_session_options(s, {{"-group", "0"}}); }, {"must follow a -cluster"});
  apply_session_options(s, {{"-cluster", "clear"}});
  EXPECT_TRUE(s.pipeline.clusters.empty());
  EXPECT_EQ(renderer_ranks(s, 4), 4);
  EXPECT_EQ(renderer_ranks(with({{"-nodes", "3"}}), 4), 3);
}

TEST(SessionSettings, LookAtViewAndTheJobsASessionMakes) {
  SessionSettings s = with({{"-eye", "1,2,3"}, {"-center", "0,0,1"}, {"-up", "0,0,1"}});
  ASSERT_TRUE(s.job.camera.look_at.has_value());
  EXPECT_EQ(s.job.camera.look_at->eye, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.job.camera.look_at->center, glm::dvec3(0, 0, 1));
  apply_session_options(s, {{"-eye", ""}});
  EXPECT_FALSE(s.job.camera.look_at.has_value());

  test::expect_input_error([] { check_ready_to_render(SessionSettings{}); }, {"no dataset: set -dataset first"});
  s = with({{"-dataset", "mesh.tet"}, {"-tf", "{0 0 0 0 0} {1 1 1 1 1}"}, {"-integration", "preintegrated"}});
  check_ready_to_render(s);
  EXPECT_TRUE(renders_mesh(s));
  const MeshRenderJob mesh = mesh_job(s);
  EXPECT_EQ(mesh.dataset, "mesh.tet");
  EXPECT_EQ(mesh.settings.integration, SegmentIntegration::Preintegrated);
  EXPECT_FALSE(renders_mesh(with({{"-dataset", "gen:blobs:8"}})));
  EXPECT_TRUE(renders_mesh(with({{"-dataset", "x.bin"}, {"-q", "x.q"}})));
  test::expect_input_error(
      [] {
        check_ready_to_render(with({{"-dataset", "m.tet"}, {"-tf", "{0 0 0 0 0}"}, {"-stride", "2"}}));
      },
      {"-stride applies to PLOT3D grids"});
  const VolumeSceneSettings volume = volume_scene_settings(with({{"-step", "0.3"}, {"-balance", "naive"}}));
  EXPECT_EQ(volume.render.step, 0.3);
  EXPECT_EQ(volume.partitioning.balance, VolumeBalance::Naive);
}

TEST(TinRequest, OptionsTheirRefusalsAndWhatPvrshKeeps) {
  const TinJob job = parse_tin_request({{"-dem", "d.asc"},
                                        {"-hierarchy", "9,3"},
                                        {"-feasibility", "strong"},
                                        {"-method", "greedy-cuts"},
                                        {"-check", "0"},
                                        {"-preview", "1"},
                                        {"-window", "1,2,3,4"},
                                        {"-time-budget", "2.5"},
                                        {"-raw", "4x4:int16"},
                                        {"-features", "f.txt"}});
  EXPECT_EQ(job.dem, "d.asc");
  EXPECT_EQ(job.epsilons, (std::vector<double>{9, 3}));
  EXPECT_EQ(job.feasibility, Feasibility::Strong);
  EXPECT_EQ(job.method, TinMethod::GreedyCuts);
  EXPECT_FALSE(job.check);
  EXPECT_TRUE(job.previews);
  EXPECT_EQ(job.window, "1,2,3,4");
  EXPECT_EQ(job.time_budget_seconds, 2.5);
  EXPECT_EQ(job.raw_layout, "4x4:int16");
  EXPECT_EQ(job.features_path, "f.txt");
  EXPECT_TRUE(job.quiet);
  test::expect_input_error(
      [] {
        parse_tin_request({{"-dem", "d"}, {"-epsilon", "1"}, {"-out", "t.obj"}});
      },
      {"bad option \"-out\": must be -check, -dem, -epsilon, -features, -feasibility, -hierarchy"});
  test::expect_input_error([] { parse_tin_request({{"-epsilon", "1"}}); }, {"tin needs -dem FILE"});
  test::expect_input_error([] { parse_tin_request({{"-dem", "d"}}); }, {"tin needs one of -epsilon E or -hierarchy"});
  test::expect_input_error(
      [] {
        parse_tin_request({{"-dem", "d"}, {"-epsilon", "1"}, {"-hierarchy", "3,2"}});
      },
      {"one of -epsilon E or -hierarchy", "not both"});
  test::expect_input_error(
      [] {
        parse_tin_request({{"-dem", "d"}, {"-epsilon", "-1"}});
      },
      {"expected a non-negative number for -epsilon but got \"-1\""});
  test::expect_input_error(
      [] {
        parse_tin_request({{"-dem", "d"}, {"-epsilon", "1"}, {"-start", "decimation"}});
      },
      {"-start: bad value \"decimation\": must be greedy-cuts or insertion"});
  test::expect_input_error(
      [] {
        parse_tin_request({{"-dem", "d"}, {"-epsilon", "1"}, {"-check", "yes"}});
      },
      {"-check: bad value \"yes\": must be 1 or 0"});
}

}  // namespace
}  // namespace pvr
