// riskplan map: OctoMap maps and worlds (maps/).
//   voxelise  a world (built-in name or YAML file) -> fully known .bt / .ot at a resolution
//   convert   any map input -> .bt / .ot
//   stats     size, known / occupied voxels per altitude band (the empirical height prior)
//   render    top and side view PNG, drawn by experiments/plots/render_map.py from CSVs
// A map input is a .bt / .ot file, a world (voxelised at --resolution), or a planners map file
// (MovingAI .map / .3dmap, .voxmap; one voxel per cell). Every output appears complete or not at
// all; bad input exits with status 2 and a message naming the file and line or field.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/result_folder.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/framework/plot_runner.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/framework/shell_word.h"
#include "riskplan/maps/conversions.h"
#include "riskplan/maps/map_statistics.h"
#include "riskplan/maps/octree_io.h"
#include "riskplan/maps/voxelise.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::cli {
namespace {

namespace fs = std::filesystem;
using maps::SensorModelOptions;

struct MapArgs {
  std::string input;
  std::string out;
  double resolution = 0.25;
  std::string sensor = "ground-truth";
  double band = 1.0;
  double threshold = 0.5;
  double cell = 0.0;  // render: 0 = the map's resolution, coarsened to at most 400 cells a side
  std::string csv_prefix;
  std::string python = experiments::DefaultPython();
  std::string script;  // empty: the bundled render_map.py
};

bool EndsWith(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

SensorModelOptions Sensor(const std::string& command, const MapArgs& a) {
  SensorModelOptions s;
  std::string error;
  if (!SensorModelOptions::FromPresetName(a.sensor, &s, &error)) {
    Fail(command, kExitBadInput, "--sensor: " + error);
  }
  return s;
}

// The map input as a tree; `world` is filled when the input is a world.
std::unique_ptr<octomap::OcTree> LoadInput(const std::string& command, const MapArgs& a,
                                           maps::World* world) {
  const SensorModelOptions sensor = Sensor(command, a);
  std::string error;
  const std::string& in = a.input;
  std::unique_ptr<octomap::OcTree> tree;
  if (EndsWith(in, ".bt") || EndsWith(in, ".ot")) {
    tree = maps::ReadOcTree(in, sensor, &error);
  } else if (EndsWith(in, ".yaml") || EndsWith(in, ".yml") ||
             (in.find('/') == std::string::npos && in.find('.') == std::string::npos)) {
    maps::World w;
    if (!maps::LoadWorld(in, &w, &error)) Fail(command, kExitBadInput, error);
    maps::VoxeliseOptions vo;
    vo.resolution_in_meters = a.resolution;
    vo.sensor = sensor;
    tree = maps::VoxeliseWorld(w, vo, &error);
    if (tree == nullptr) error = "--resolution: " + error;
    if (world != nullptr) *world = std::move(w);
  } else {
    VoxelGrid grid;
    if (!LoadMap(in, &grid, nullptr, &error)) Fail(command, kExitBadInput, error);
    tree = maps::OcTreeFromVoxelGrid(grid, sensor, &error);
    if (tree == nullptr) error = in + ": " + error;
  }
  if (tree == nullptr) Fail(command, kExitBadInput, error);
  return tree;
}

void CheckOutExtension(const std::string& command, const std::string& out) {
  if (!EndsWith(out, ".bt") && !EndsWith(out, ".ot")) {
    Fail(command, kExitBadInput, "--out: " + out + ": the map file must end in .bt or .ot");
  }
}

void WriteTree(const std::string& command, const octomap::OcTree& tree, const std::string& out) {
  std::string error;
  if (!maps::WriteOcTree(tree, out, &error)) Fail(command, kExitBadInput, error);
  const maps::MapStatistics s = maps::ComputeStatistics(tree, 1e9, 0.5);
  std::cout << "wrote " << out << ": " << s.known_voxels << " known voxels of "
            << tree.getResolution() << " m (" << s.occupied_voxels << " occupied), " << tree.size()
            << " nodes\n";
}

// Refuses --out naming the same file as --map (it would be replaced by the result).
void CheckOutIsNotInput(const std::string& command, const MapArgs& a) {
  CheckOutputsAreNotInputs(command, {{"--out", a.out}}, {{"--map", a.input}});
}

void RunVoxelise(const MapArgs& a) {
  const std::string command = "map voxelise";
  CheckOutExtension(command, a.out);
  CheckOutIsNotInput(command, a);
  maps::World w;
  std::string error;
  if (!maps::LoadWorld(a.input, &w, &error)) Fail(command, kExitBadInput, error);
  maps::VoxeliseOptions vo;
  vo.resolution_in_meters = a.resolution;
  vo.sensor = Sensor(command, a);
  const auto tree = maps::VoxeliseWorld(w, vo, &error);
  if (tree == nullptr) Fail(command, kExitBadInput, "--resolution: " + error);
  WriteTree(command, *tree, a.out);
}

void RunConvert(const MapArgs& a) {
  const std::string command = "map convert";
  CheckOutExtension(command, a.out);
  CheckOutIsNotInput(command, a);
  const auto tree = LoadInput(command, a, nullptr);
  WriteTree(command, *tree, a.out);
}

void RunStats(const MapArgs& a) {
  const std::string command = "map stats";
  if (!(a.band > 0.0)) Fail(command, kExitBadInput, "--band must be > 0 (metres)");
  CheckOutIsNotInput(command, a);
  const auto tree = LoadInput(command, a, nullptr);
  const maps::MapStatistics s = maps::ComputeStatistics(*tree, a.band, a.threshold);
  std::cout << "riskplan map stats: " << a.input << "\n" << s.Report();
  if (a.out.empty()) return;
  AtomicFileWriter w;
  std::string error;
  if (!w.Open(a.out, &error)) Fail(command, kExitBadInput, error);
  w.stream() << experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan map stats"))
             << "# map " << a.input << "\n"
             << experiments::CommentLines(s.Report())
             << "min_z_m,max_z_m,known_voxels,occupied_voxels,occupied_fraction\n";
  for (const maps::AltitudeBand& b : s.bands) {
    w.stream() << FormatNumber(b.min_z) << ',' << FormatNumber(b.max_z) << ',' << b.known_voxels
               << ',' << b.occupied_voxels << ',' << FormatNumber(b.OccupiedFraction()) << '\n';
  }
  if (!w.Commit(&error)) Fail(command, kExitBadInput, error);
  std::cout << "wrote " << a.out << "\n";
}

// The CSVs render_map.py reads: the two projections and, for worlds, the primitives.
bool WriteRenderCsvs(const maps::MapProjections& p, const maps::World* world,
                     const std::string& prefix, const std::string& header, std::string* error) {
  const GridGeometry& g = p.grid;
  const double r = g.resolution();
  AtomicFileWriter top, side, shapes;
  if (!top.Open(prefix + ".top.csv", error) || !side.Open(prefix + ".side.csv", error))
    return false;
  top.stream() << header << "x_m,y_m,top_m,known_fraction\n";
  for (int y = 0; y < g.ny(); ++y)
    for (int x = 0; x < g.nx(); ++x) {
      const std::size_t i = static_cast<std::size_t>(x + g.nx() * y);
      top.stream() << FormatNumber(g.origin().x + (x + 0.5) * r) << ','
                   << FormatNumber(g.origin().y + (y + 0.5) * r) << ','
                   << (std::isnan(p.top_height[i]) ? std::string("nan")
                                                   : FormatNumber(p.top_height[i]))
                   << ',' << FormatNumber(p.top_known_fraction[i]) << '\n';
    }
  side.stream() << header << "x_m,z_m,occupied_fraction,known_fraction\n";
  for (int z = 0; z < g.nz(); ++z)
    for (int x = 0; x < g.nx(); ++x) {
      const std::size_t i = static_cast<std::size_t>(x + g.nx() * z);
      side.stream() << FormatNumber(g.origin().x + (x + 0.5) * r) << ','
                    << FormatNumber(g.origin().z + (z + 0.5) * r) << ','
                    << FormatNumber(p.side_occupied_fraction[i]) << ','
                    << FormatNumber(p.side_known_fraction[i]) << '\n';
    }
  if (!top.Commit(error) || !side.Commit(error)) return false;
  if (world == nullptr) return true;
  if (!shapes.Open(prefix + ".shapes.csv", error)) return false;
  shapes.stream() << header << "kind,label,cx_m,cy_m,cz_m,sx_m,sy_m,sz_m,yaw_rad\n";
  for (const maps::Box& b : world->boxes) {
    shapes.stream() << "box," << b.label << ',' << FormatNumber(b.center.x) << ','
                    << FormatNumber(b.center.y) << ',' << FormatNumber(b.center.z) << ','
                    << FormatNumber(b.size.x) << ',' << FormatNumber(b.size.y) << ','
                    << FormatNumber(b.size.z) << ',' << FormatNumber(b.yaw_in_radians) << '\n';
  }
  for (const maps::Cylinder& c : world->cylinders) {
    shapes.stream() << "cylinder," << c.label << ',' << FormatNumber(c.center.x) << ','
                    << FormatNumber(c.center.y) << ',' << FormatNumber(c.center.z) << ','
                    << FormatNumber(2 * c.radius) << ',' << FormatNumber(2 * c.radius) << ','
                    << FormatNumber(c.height) << ",0\n";
  }
  for (const maps::Surface& s : world->surfaces) {
    shapes.stream() << "surface," << s.label << ',' << FormatNumber(s.center_x) << ','
                    << FormatNumber(s.center_y) << ",0," << FormatNumber(s.size_x) << ','
                    << FormatNumber(s.size_y) << ",0," << FormatNumber(s.yaw_in_radians) << '\n';
  }
  return shapes.Commit(error);
}

void RunRender(const MapArgs& a) {
  const std::string command = "map render";
  if (!EndsWith(a.out, ".png"))
    Fail(command, kExitBadInput, "--out: " + a.out + " must end in .png");
  const std::string script = a.script.empty() ? experiments::PlotScript("render_map.py") : a.script;
  if (!fs::exists(script)) Fail(command, kExitBadInput, "--script: " + script + " not found");
  {
    const fs::path parent = fs::path(a.out).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec)) {
      Fail(command, kExitBadInput,
           "--out " + a.out + ": folder " + parent.string() + " does not exist");
    }
    if (const std::string problem = CheckReplaceableFile(a.out); !problem.empty()) {
      Fail(command, kExitBadInput, "--out " + problem);
    }
    CheckOutIsNotInput(command, a);
  }
  maps::World world;
  const auto tree = LoadInput(command, a, &world);
  const bool is_world = !world.source.empty();
  double cell = a.cell;
  std::string error;
  const maps::MapStatistics s = maps::ComputeStatistics(*tree, 1e9, a.threshold);
  if (cell <= 0.0) {
    // The map's resolution, coarsened by whole voxels to at most 400 cells along x and y.
    const double extent = std::max(s.known_bounds.max.x - s.known_bounds.min.x,
                                   s.known_bounds.max.y - s.known_bounds.min.y);
    cell = tree->getResolution() * std::max(1.0, std::ceil(extent / tree->getResolution() / 400.0));
  }
  maps::MapProjections p;
  if (!maps::ComputeProjections(*tree, cell, a.threshold, &p, &error)) {
    Fail(command, kExitBadInput,
         (error.rfind("render", 0) == 0 ? "--cell: " : a.input + ": ") + error);
  }
  static std::atomic<int> counter{0};
  const bool keep = !a.csv_prefix.empty();
  const std::string prefix =
      keep ? a.csv_prefix
           : (fs::temp_directory_path() /
              ("riskplan-render-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
                 .string();
  const std::string header =
      experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan map render")) + "# map " +
      a.input + "\n# cell_m " + FormatNumber(cell) + "\n";
  auto cleanup = [&] {
    if (keep) return;
    for (const char* ext : {".top.csv", ".side.csv", ".shapes.csv"}) fs::remove(prefix + ext);
  };
  if (!WriteRenderCsvs(p, is_world ? &world : nullptr, prefix, header, &error)) {
    cleanup();
    Fail(command, kExitBadInput, error);
  }
  // The script writes a temporary next to --out; it is renamed only when the plot succeeded.
  const std::string temp = a.out + ".tmp." + std::to_string(::getpid()) + ".png";
  const std::string title =
      (is_world ? "world " + world.name : a.input) + " (cells of " + FormatNumber(cell) + " m)";
  std::vector<std::string> args{
      "--top", prefix + ".top.csv", "--side", prefix + ".side.csv", "--title", title, "--out",
      temp};
  if (is_world) {
    args.push_back("--shapes");
    args.push_back(prefix + ".shapes.csv");
  }
  std::string plot_error;
  const bool plotted = experiments::RunPython(a.python, script, args, &plot_error);
  cleanup();
  std::error_code ec;
  if (!plotted || !fs::exists(temp)) {
    fs::remove(temp, ec);
    Fail(command, kExitNotSolved,
         "the plot failed (" + (plotted ? script + " wrote no " + temp : plot_error) +
             "); nothing written");
  }
  fs::rename(temp, a.out, ec);
  if (ec) {
    fs::remove(temp, ec);
    Fail(command, kExitBadInput, a.out + ": cannot rename the plot into place: " + ec.message());
  }
  std::cout << "wrote " << a.out << (keep ? " and " + prefix + ".*.csv" : "") << "\n";
}

void AddInputOptions(CLI::App* sub, MapArgs* a, const char* what) {
  sub->add_option("--map", a->input, what)->required();
  sub->add_option("--resolution", a->resolution,
                  "Voxel edge in metres when the input is a world (> 0)");
  sub->add_option("--sensor", a->sensor,
                  "Sensor model of the tree: ground-truth (free 0.001, occupied 0.999), octomap "
                  "(OctoMap's defaults) or reference (PX4 global_planner); .bt leaves take its "
                  "clamping values")
      ->check(CLI::IsMember({"ground-truth", "octomap", "reference"}));
}

}  // namespace

void RegisterMapCommand(CLI::App& app) {
  auto a = std::make_shared<MapArgs>();
  CLI::App* map = app.add_subcommand(
      "map", "OctoMap maps and worlds: voxelise a world, convert maps, statistics, renderings");
  map->require_subcommand(1);
  const char* input_help =
      "Map: .bt / .ot file, a world (built-in name: "
      "default, two-houses; or a .yaml file), or "
      "a MovingAI .map / .3dmap or .voxmap file";

  CLI::App* vox = map->add_subcommand(
      "voxelise", "Voxelise a world into a fully known OctoMap (.bt or .ot by extension)");
  vox->add_option("--world", a->input,
                  "World: a built-in name (default, two-houses) or a YAML file")
      ->required();
  vox->add_option("--resolution", a->resolution, "Voxel edge in metres (> 0)");
  vox->add_option("--sensor", a->sensor, "Sensor model (free / occupied values), see 'map stats'")
      ->check(CLI::IsMember({"ground-truth", "octomap", "reference"}));
  vox->add_option("--out", a->out, "Output .bt or .ot file")->required();
  vox->callback([a] { RunVoxelise(*a); });

  CLI::App* conv = map->add_subcommand("convert", "Convert any map input to .bt or .ot");
  AddInputOptions(conv, a.get(), input_help);
  conv->add_option("--out", a->out, "Output .bt or .ot file")->required();
  conv->callback([a] { RunConvert(*a); });

  CLI::App* stats = map->add_subcommand(
      "stats",
      "Print size and known / occupied voxels per altitude band (the empirical height "
      "prior, thesis fig. 5.1)");
  AddInputOptions(stats, a.get(), input_help);
  stats->add_option("--band", a->band, "Altitude band height in metres (> 0)");
  stats->add_option("--threshold", a->threshold, "A voxel is occupied at or above this occupancy");
  stats->add_option("--out", a->out, "Also write the bands as CSV");
  stats->callback([a] { RunStats(*a); });

  CLI::App* render =
      map->add_subcommand("render",
                          "Render a top view (height of the highest occupied cell) and a side view "
                          "(occupied fraction along y) as one PNG, with matplotlib");
  AddInputOptions(render, a.get(), input_help);
  render->add_option("--out", a->out, "Output .png")->required();
  render->add_option("--cell", a->cell,
                     "Render cell edge in metres, a multiple of the map resolution (default: the "
                     "resolution, coarsened to at most 400 cells a side)");
  render->add_option("--threshold", a->threshold, "A cell is occupied at or above this occupancy");
  render->add_option("--csv-prefix", a->csv_prefix,
                     "Keep the plotted data as <prefix>.top.csv, .side.csv (and .shapes.csv)");
  render->add_option("--python", a->python, "Python 3 interpreter with matplotlib");
  render->add_option("--script", a->script,
                     "The plotting script (default: the bundled render_map.py)");
  render->callback([a] { RunRender(*a); });
}

}  // namespace riskplan::cli
