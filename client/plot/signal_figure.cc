// --what signal: the signal a design ends in and its instantaneous power (u(t) − u0)² (the
// paper's Figs. 2a, 4a, 6a), with the amplitude bound u0 ± u_max when the design has one.

#include <algorithm>

#include "client/plot/figures.h"
#include "core/invalid_argument.h"
#include "core/simulation/input_realization.h"

#include <nlohmann/json.hpp>

namespace foid::client {

using nlohmann::json;

Figure SignalFigure(const PlotInput& input, const FigureOptions& options) {
  const DesignRow& row = SolvedRowAt(input, options.power_bound);
  // The result's own signal as played (offset and lead-in included); a row that carries none
  // (an experiment too large to) is realized here as the Gaussian design signal is, from the
  // same spectrum, N and signal seed.
  const std::optional<result::Signal>& signal = row.signal;
  const bool stored = signal && signal->u;
  const std::vector<double> u = stored ? *signal->u
                                       : RealizeInput(row.c, static_cast<std::size_t>(input.samples),
                                                      input.signal_seed).u;
  const double offset = stored ? signal->offset : 0.0;
  const std::string type = stored ? ToString(signal->type) : "gaussian";
  // A pointer into the signal, not a copy of the optional (GCC 12 warned, wrongly, that the
  // copy may be used uninitialized).
  const double* bound = stored && signal->amplitude_bound ? &*signal->amplitude_bound : nullptr;
  const std::string making =
      stored && signal->periodic
          ? "period " + std::to_string(signal->periodic->period) + ", lead-in " +
                std::to_string(signal->periodic->lead_in)
          : "seed " + std::to_string(stored && signal->gaussian ? signal->gaussian->seed : input.signal_seed);
  const double ts = input.setup.sampling_period_s;
  std::vector<std::vector<double>> points;
  double sum = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double deviation = u[k] - offset;
    points.push_back({static_cast<double>(k) * ts, u[k], deviation * deviation});
    sum += deviation * deviation;
    peak = std::max(peak, deviation * deviation);
  }
  const double mean_power = sum / static_cast<double>(u.size());
  Figure figure;
  figure.size = {900, 760};
  GnuplotScript& script = figure.script;
  script.DataBlock("signal", points);
  script.Line("set multiplot layout 2,1 title " +
              GnuplotScript::QuoteLines({"Realized " + type + " input, " + BoundLabel(row),
                                         PlantLabel(input) + " (" + making + ")"}));
  StyleAxes(script, "Input signal");
  AlignPanel(script, 0.1, 0.97);
  // The same time axis in both panels, ending at the last sample (autoscale would round
  // each panel's end to its own tic).
  script.Line("set xrange [0:" + FormatNumber(static_cast<double>(u.size() - 1) * ts) + "]");
  // The bound is named in the panel's title, not a key: a multisine fills the panel's area.
  std::string bound_lines;
  if (bound != nullptr) {
    const double u_max = *bound;
    for (double level : {offset + u_max, offset - u_max})
      bound_lines += ", " + FormatNumber(level) + " with lines dt 2 lw 2 lc rgb 'black' notitle";
    script.Line("set title " + GnuplotScript::Quote("Input signal within u0 ± u_max = " + FormatNumber(offset) +
                                                    " ± " + FormatNumber(u_max) + " (dashed)"));
  }
  script.Line("unset key");  // one series, named by the panel's title and y label
  script.Line("set xlabel 't (s)'")
      .Line("set ylabel 'u(t) (input units)'")
      .Line("plot $signal using 1:2 with steps lw 1 lc rgb '#1f77b4' title 'u(t)'" + bound_lines);
  StyleAxes(script, "Instantaneous power (sample mean " + FormatNumber(mean_power) + ", maximum " +
                        FormatNumber(peak) + ")");
  AlignPanel(script, 0.1, 0.97);
  script.Line("set key inside top right box");
  // Headroom above the largest sample for the key: a periodic signal reaches its peak often.
  script.Line("set yrange [0:" + FormatNumber(1.35 * peak) + "]");
  script.Line(offset == 0.0 ? "set ylabel 'u(t)² (input units²)'" : "set ylabel '(u(t) − u0)² (input units²)'")
      .Line("plot $signal using 1:3 with impulses lc rgb '#d62728' title " +
            GnuplotScript::Quote(offset == 0.0 ? "u(t)²" : "(u(t) − u0)²") + ", " +
            FormatNumber(mean_power) + " with lines dt 2 lw 2 lc rgb 'black' title " +
            GnuplotScript::Quote("mean power " + FormatNumber(mean_power)))
      .Line("unset multiplot");
  return figure;
}

}  // namespace foid::client
