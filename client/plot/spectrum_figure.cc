// --what spectrum: Φu(ω) of every designed input on one log-frequency axis (the paper's
// Figs. 2b, 4b, 6b show one δ each; several bounds side by side show how the shape moves),
// with the periodogram of the signal each design ends in, where the result carries it.

#include <cmath>
#include <complex>
#include <numbers>

#include "client/plot/figures.h"
#include "core/simulation/input_realization.h"
#include "core/simulation/real_dft.h"

namespace foid::client {
namespace {

// The periodogram |X_k|²/n of the measured samples (after the lead-in) of a row's signal, at
// ω_k = 2πk/(n Ts), k = 1 … ⌊n/2⌋: for a multisine of whole periods its lines lie on Φu; for a
// binary or Gaussian signal it scatters about Φu. A periodic signal is transformed over one
// period (its lines), any other over its N samples.
std::vector<std::vector<double>> Periodogram(const result::Signal& signal, double ts) {
  const std::vector<double>& u = *signal.u;
  const double offset = signal.offset;
  const std::size_t lead_in = signal.periodic ? static_cast<std::size_t>(signal.periodic->lead_in) : 0;
  const std::size_t period = signal.periodic ? static_cast<std::size_t>(signal.periodic->period) : 0;
  const std::size_t n = period > 0 ? period : u.size() - lead_in;
  std::vector<double> measured(n);
  for (std::size_t t = 0; t < n; ++t) measured[t] = u[lead_in + t] - offset;
  const std::vector<std::complex<double>> lines = RealDft(n).Forward(measured);
  std::vector<std::vector<double>> points;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const double value = std::norm(lines[k]) / static_cast<double>(n);
    const double omega = 2.0 * std::numbers::pi * static_cast<double>(k) / (static_cast<double>(n) * ts);
    points.push_back({omega, value > 0.0 ? value : std::nan("")});
  }
  return points;
}

}  // namespace

Figure SpectrumFigure(const PlotInput& input) {
  const double ts = input.setup.sampling_period_s;
  const double nyquist = std::numbers::pi / ts;
  // Φu is a cosine polynomial in ωTs: from two decades below the ORA band's low edge (where
  // it is flat) to the Nyquist frequency, where the discrete spectrum ends.
  const std::vector<double> omega =
      LogSpace(std::min(input.setup.model_ora.band_low_rad_s / 100.0, nyquist / 1e4), nyquist, 400);
  Figure figure;
  figure.size = {900, 600};
  GnuplotScript& script = figure.script;
  std::string plots;
  int series = 0;
  for (const DesignRow* row : input.SolvedRows()) {
    std::vector<std::vector<double>> points;
    for (double w : omega) {
      const double phi = SpectrumAt(row->c, w * ts);
      points.push_back({w, phi > 0.0 ? phi : std::nan("")});  // log axis: Φu = 0 is a gap
    }
    const std::string name = "spectrum" + std::to_string(series++);
    script.DataBlock(name, points);
    plots += (plots.empty() ? "plot " : ", ") + std::string("$") + name +
             " using 1:2 with lines lw 2 lc " + std::to_string(series) + " title " +
             GnuplotScript::Quote("Φu(ω), " + BoundLabel(*row));
    if (row->signal && row->signal->u) {
      const std::string lines = name + "_periodogram";
      script.DataBlock(lines, Periodogram(*row->signal, ts));
      plots += ", $" + lines + " using 1:2 with points pt 7 ps 0.5 lc " + std::to_string(series) +
               " title " + GnuplotScript::Quote("periodogram of the " + std::string(ToString(row->signal->type)) +
                                                " signal, " + BoundLabel(*row));
    }
  }
  StyleAxes(script, "");
  script.Line("set title " + GnuplotScript::QuoteLines({"Designed input spectrum Φu(ω) = c₀ + 2 Σ cₖ cos(kωTs)",
                                                        PlantLabel(input) + ", N = " + std::to_string(input.samples) +
                                                            ", Ts = " + FormatNumber(ts) + " s"}));
  // Top right is empty: every design's Φu falls off towards the Nyquist frequency.
  script.Line("set key inside top right box");
  script.Line("set logscale x 10")
      .Line("set logscale y 10")
      .Line("set format y '%g'")
      .Line("set xlabel " + GnuplotScript::Quote("ω (rad/s)"))
      // The unit of the text report and the export's phi_u: Φu is a density over ωTs in
      // rad/sample (c₀ = (1/2π) ∫ Φu over [−π, π]), drawn against ω in rad/s.
      .Line("set ylabel " + GnuplotScript::Quote("Φu(ω) ((input units)² per rad/sample)"))
      .Line("set xrange [*:" + std::to_string(nyquist) + "]")
      .Line(plots);
  return figure;
}

}  // namespace foid::client
