#pragma once

// A reader for the SVG that gnuplot's svg terminal writes, enough to check what a figure
// draws: every plotted series is a <g id="gnuplot_plot_K[panel]"> group whose first <text>
// is its legend, lines are <path d='M x,y L x,y …'> and point marks are <use … translate(x,y)>.

#include <string>
#include <vector>

namespace foid::client::testing {

struct SvgSeries {
  std::string id;      ///< "gnuplot_plot_2b": series 2 of panel b
  std::string legend;  ///< the key entry's text (XML entities as written)
  int line_points = 0; ///< vertices of the series' paths
  int marks = 0;       ///< point symbols drawn
};

struct SvgFigure {
  std::vector<SvgSeries> series;
  std::vector<std::string> texts;  ///< every <text> (titles, axis labels, tick labels, legends)
};

// Plain string search, not std::regex: libstdc++'s regex recurses once per character, and a
// path of thousands of vertices overflows the stack (seen under AddressSanitizer).
inline std::vector<std::string> Between(const std::string& text, const std::string& open, const std::string& close) {
  std::vector<std::string> found;
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    at += open.size();
    const std::size_t stop = text.find(close, at);
    if (stop == std::string::npos) break;
    found.push_back(text.substr(at, stop - at));
    at = stop;
  }
  return found;
}

inline SvgFigure ReadGnuplotSvg(const std::string& svg) {
  SvgFigure figure;
  figure.texts = Between(svg, "<text>", "</text>");
  const std::string group = "<g id=\"gnuplot_plot_";
  std::vector<std::size_t> starts;
  for (std::size_t at = svg.find(group); at != std::string::npos; at = svg.find(group, at + 1)) starts.push_back(at);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t stop = k + 1 < starts.size() ? starts[k + 1] : svg.size();
    const std::string chunk = svg.substr(starts[k], stop - starts[k]);
    SvgSeries series;
    series.id = chunk.substr(7, chunk.find('"', 7) - 7);
    const std::vector<std::string> legends = Between(chunk, "<text>", "</text>");
    if (!legends.empty()) series.legend = legends.front();
    for (const std::string& d : Between(chunk, " d='", "'"))
      for (char c : d) series.line_points += (c == 'M' || c == 'L');
    for (const std::string& use : Between(chunk, "<use xlink:href='#gpPt", ">"))
      series.marks += use.find("transform='translate") != std::string::npos;
    figure.series.push_back(series);
  }
  return figure;
}

inline bool HasText(const SvgFigure& figure, const std::string& wanted) {
  for (const std::string& t : figure.texts)
    if (t.find(wanted) != std::string::npos) return true;
  return false;
}

// Numeric tick labels (texts that parse whole as numbers).
inline std::vector<double> NumericTexts(const SvgFigure& figure) {
  std::vector<double> numbers;
  for (const std::string& t : figure.texts) {
    try {
      std::size_t used = 0;
      const double value = std::stod(t, &used);
      if (used == t.size()) numbers.push_back(value);
    } catch (...) {
    }
  }
  return numbers;
}

}  // namespace foid::client::testing
