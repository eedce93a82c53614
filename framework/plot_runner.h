// The one way riskplan finds and runs its Python plot scripts and finds its bundled data.
//
// Resources: an installed riskplan (cmake --install) finds them in <prefix>/share/riskplan, found
// from its own executable (<prefix>/bin/riskplan, read from /proc/self/exe); a riskplan run from
// its build tree finds them in the source tree it was built from.
// Python: Debian's /usr/bin/python3 (which python3-matplotlib installs for) when it exists, else
// python3 on PATH; a pyenv or venv python3 first in PATH may lack matplotlib.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace riskplan::experiments {

// The folder of the plot scripts (plot_flight.py, render_map.py, ...).
std::filesystem::path PlotsDir();
// A plot script by file name, in PlotsDir().
std::string PlotScript(const std::string& name);
// The bundled MovingAI 2-D maps and scenarios (arena.map, ...).
std::filesystem::path MovingAi2DDir();

// The interpreter the plot scripts run with by default.
std::string DefaultPython();

// Runs `python script args...` with MPLBACKEND=Agg and no shell in between (arguments are passed
// as they are: no quoting). Returns true when it exits with status 0; otherwise false and a
// message naming the command and its exit status in *error.
bool RunPython(const std::string& python, const std::string& script,
               const std::vector<std::string>& args, std::string* error);

}  // namespace riskplan::experiments
