// An MPI program for the pipeline tests: two renders in one job with different
// cluster configurations, reconfigured in between without restarting.
// Usage: reconfigure_session DATASET TF OUTDIR
#include <mpi.h>

#include <string>

#include "pvr/scenes/volume_pipeline_job.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc != 4) return 2;
  pvr::VolumeRenderJob first;
  first.dataset = argv[1];
  first.tf = argv[2];
  first.width = 96;
  first.height = 80;
  first.quiet = true;
  first.rotation = pvr::parse_rotation("0,1,0", "0,360:4");
  first.out_pattern = std::string(argv[3]) + "/first/f%03d.png";
  pvr::VolumeRenderJob second = first;
  second.rotation = pvr::parse_rotation("1,2,3", "30,390:4");
  second.camera.projection = pvr::Projection::Perspective;
  second.out_pattern = std::string(argv[3]) + "/second/f%03d.png";
  // 7 ranks: r,4 + c,1, then two groups of r,2 composited by the collector... and one c,1 for group 0.
  pvr::PipelineOptions a, b;
  a.clusters = pvr::parse_cluster_option("r,4", std::nullopt);
  for (auto s : pvr::parse_cluster_option("c,1", std::nullopt)) a.clusters.push_back(s);
  b.clusters = pvr::parse_cluster_option("r,2", std::string("0,1"));
  for (auto s : pvr::parse_cluster_option("c,1", std::string("0"))) b.clusters.push_back(s);
  b.tokens = 1;
  const int code = pvr::run_volume_pipeline_session({first, second}, {a, b});
  MPI_Finalize();
  return code;
}
