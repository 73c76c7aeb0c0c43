#pragma once

// A reader for the SVG that gnuplot's svg terminal writes, enough to check what a figure
// draws: every plotted series is a <g id="gnuplot_plot_K[panel]"> group whose first <text>
// is its legend, lines are <path d='M x,y L x,y …'> and point marks are <use … translate(x,y)>.

#include <regex>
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

inline SvgFigure ReadGnuplotSvg(const std::string& svg) {
  SvgFigure figure;
  const std::regex text(R"(<text>([^<]*)</text>)");
  for (std::sregex_iterator m(svg.begin(), svg.end(), text), end; m != end; ++m)
    figure.texts.push_back((*m)[1].str());
  const std::regex group(R"re(<g id="(gnuplot_plot_[0-9]+[a-z]*)")re");
  std::vector<std::pair<std::size_t, std::string>> starts;
  for (std::sregex_iterator m(svg.begin(), svg.end(), group), end; m != end; ++m)
    starts.emplace_back(m->position(), (*m)[1].str());
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t stop = k + 1 < starts.size() ? starts[k + 1].first : svg.size();
    const std::string chunk = svg.substr(starts[k].first, stop - starts[k].first);
    SvgSeries series;
    series.id = starts[k].second;
    std::smatch legend;
    if (std::regex_search(chunk, legend, text)) series.legend = legend[1].str();
    const std::regex path(R"(<path[^>]* d='([^']*)')");
    for (std::sregex_iterator m(chunk.begin(), chunk.end(), path), end; m != end; ++m) {
      const std::string d = (*m)[1].str();
      for (char c : d) series.line_points += (c == 'M' || c == 'L');
    }
    const std::regex mark(R"(<use xlink:href='#gpPt[0-9]+' transform='translate)");
    series.marks = static_cast<int>(std::distance(std::sregex_iterator(chunk.begin(), chunk.end(), mark),
                                                  std::sregex_iterator()));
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
