#include "client/export/mat_export.h"

#include <limits>
#include <memory>
#include <vector>

#include "client/export/matio_library.h"
#include "core/invalid_argument.h"

namespace foid::client {
namespace {

struct MatFileCloser {
  void operator()(mat_t* file) const { Matio().close(file); }
};
struct MatVariableFreer {
  void operator()(matvar_t* variable) const { Matio().var_free(variable); }
};
using MatFile = std::unique_ptr<mat_t, MatFileCloser>;
using MatVariable = std::unique_ptr<matvar_t, MatVariableFreer>;

// A real double matrix; `column_major` holds rows × columns values, column after column
// (MATLAB's order, which Eigen's default storage shares). matio copies the data.
MatVariable DoubleMatrix(const char* name, std::size_t rows, std::size_t columns,
                         const double* column_major) {
  size_t dims[2] = {rows, columns};
  MatVariable variable(Matio().var_create(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                     const_cast<double*>(column_major), 0));
  Require(variable != nullptr, "--out", std::string("matio could not create the variable ") +
                                            (name ? name : "(struct field)"));
  return variable;
}

MatVariable Row(const char* name, const std::vector<double>& values) {
  return DoubleMatrix(name, 1, values.size(), values.data());
}

MatVariable Scalar(const char* name, double value) { return DoubleMatrix(name, 1, 1, &value); }

MatVariable Matrix(const char* name, const Eigen::MatrixXd& matrix) {
  return DoubleMatrix(name, static_cast<std::size_t>(matrix.rows()),
                      static_cast<std::size_t>(matrix.cols()), matrix.data());
}

MatVariable Text(const char* name, const std::string& text) {
  size_t dims[2] = {1, text.size()};
  MatVariable variable(Matio().var_create(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                                     const_cast<char*>(text.data()), 0));
  Require(variable != nullptr, "--out", std::string("matio could not create the variable ") + name);
  return variable;
}

// Columns of equal length side by side (u of every bound, Φu of every design …).
Eigen::MatrixXd Columns(const std::vector<std::vector<double>>& columns) {
  Eigen::MatrixXd matrix(static_cast<Eigen::Index>(columns.front().size()),
                         static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j)
    for (std::size_t i = 0; i < columns[j].size(); ++i)
      matrix(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = columns[j][i];
  return matrix;
}

bool SameLength(const std::vector<std::vector<double>>& columns) {
  if (columns.empty() || columns.front().empty()) return false;
  for (const std::vector<double>& column : columns)
    if (column.size() != columns.front().size()) return false;
  return true;
}

double BoundOrNan(const std::optional<double>& bound) {
  return bound.value_or(std::numeric_limits<double>::quiet_NaN());
}

class MatWriter {
 public:
  explicit MatWriter(const std::string& path)
      : path_(path), file_(Matio().create_ver(path.c_str(), nullptr, MAT_FT_MAT5)) {
    Require(file_ != nullptr, "--out", "cannot create the MAT file " + path);
  }
  void Write(MatVariable variable) {
    Require(Matio().var_write(file_.get(), variable.get(), MAT_COMPRESSION_NONE) == 0, "--out",
            "writing a variable to " + path_ + " failed");
  }

 private:
  std::string path_;
  MatFile file_;
};

// A 1×1 struct of the given fields, which it takes ownership of.
MatVariable Struct(const char* name, std::vector<std::pair<const char*, MatVariable>> fields) {
  std::vector<const char*> names;
  for (const auto& field : fields) names.push_back(field.first);
  names.push_back(nullptr);
  size_t dims[2] = {1, 1};
  MatVariable structure(Matio().var_create_struct(name, 2, dims, names.data()));
  Require(structure != nullptr, "--out", std::string("matio could not create the struct ") + name);
  for (auto& [field, value] : fields)
    Matio().var_set_struct_field_by_name(structure.get(), field, 0, value.release());
  return structure;
}

MatVariable ModelStruct(const char* name, const ExportModel& model, const ExportData* oe) {
  std::vector<std::pair<const char*, MatVariable>> fields;
  fields.emplace_back("num", Row(nullptr, model.num));
  fields.emplace_back("den", Row(nullptr, model.den));
  fields.emplace_back("dt", Scalar(nullptr, model.dt));
  fields.emplace_back("A", Matrix(nullptr, model.a));
  fields.emplace_back("B", Matrix(nullptr, model.b));
  fields.emplace_back("C", Matrix(nullptr, model.c));
  fields.emplace_back("D", Scalar(nullptr, model.d));
  if (oe != nullptr) {
    fields.emplace_back("nk", Scalar(nullptr, oe->delay));
    fields.emplace_back("b", Row(nullptr, oe->oe_b));
    fields.emplace_back("f", Row(nullptr, oe->oe_f));
  }
  return Struct(name, std::move(fields));
}

// An identify job's θ̂ (NaN standard deviation for a fixed entry), its covariance over
// `free`, the fit, the OE model at θ̂ and the fractional fit when there is one.
void WriteIdentified(const ExportData& data, MatWriter& mat) {
  const IdentifiedModel& estimate = *data.identified;
  std::vector<double> deviations;
  for (int i = 0; i < static_cast<int>(estimate.theta.size()); ++i)
    deviations.push_back(estimate.StandardDeviationOf(i).value_or(std::numeric_limits<double>::quiet_NaN()));
  mat.Write(Row("theta_hat", estimate.theta));
  mat.Write(Row("theta_hat_sd", deviations));
  mat.Write(Matrix("theta_hat_covariance", estimate.covariance));
  mat.Write(Scalar("loss", estimate.loss));
  mat.Write(Scalar("fit_percent", estimate.fit_percent));
  mat.Write(Scalar("noise_variance_hat", estimate.noise_variance));
  const ExportModel& model = data.identified_discrete;
  std::vector<std::pair<const char*, MatVariable>> oe_hat;
  oe_hat.emplace_back("num", Row(nullptr, model.num));
  oe_hat.emplace_back("den", Row(nullptr, model.den));
  oe_hat.emplace_back("dt", Scalar(nullptr, model.dt));
  oe_hat.emplace_back("nk", Scalar(nullptr, estimate.model.delay));
  oe_hat.emplace_back("b", Row(nullptr, estimate.model.b));
  oe_hat.emplace_back("f", Row(nullptr, estimate.model.f));
  mat.Write(Struct("oe_hat", std::move(oe_hat)));
  if (!estimate.fractional) return;
  const FractionalFitEstimate& fit = *estimate.fractional;
  std::vector<std::pair<const char*, MatVariable>> fractional;
  fractional.emplace_back("gain", Scalar(nullptr, fit.gain));
  fractional.emplace_back("time_constant_s", Scalar(nullptr, fit.time_constant_s));
  fractional.emplace_back("alpha", Scalar(nullptr, fit.alpha));
  fractional.emplace_back("sd", Row(nullptr, {fit.gain_sd, fit.time_constant_sd_s, fit.alpha_sd}));
  fractional.emplace_back("covariance", Matrix(nullptr, fit.covariance));
  fractional.emplace_back("loss", Scalar(nullptr, fit.loss));
  fractional.emplace_back("noise_variance", Scalar(nullptr, fit.noise_variance));
  mat.Write(Struct("fractional", std::move(fractional)));
}

}  // namespace

void WriteExportMat(const ExportData& data, const std::string& path) {
  MatWriter mat(path);
  mat.Write(Scalar("Ts", data.sampling_period_s));
  mat.Write(Text("kind", ToString(data.kind)));
  mat.Write(ModelStruct("ora", data.continuous, nullptr));
  mat.Write(ModelStruct("oe", data.discrete, &data));
  mat.Write(Row("theta0", data.theta0));
  mat.Write(Row("free", std::vector<double>(data.free.begin(), data.free.end())));

  std::vector<double> bounds;
  std::vector<std::vector<double>> u, y, c, phi;
  const std::vector<double> grid = SpectrumGridRadS(data.sampling_period_s);
  for (const ExportBound& bound : data.bounds) {
    bounds.push_back(BoundOrNan(bound.power_bound));
    u.push_back(bound.u);
    y.push_back(bound.y);
    if (bound.spectrum_c.empty()) continue;
    c.push_back(bound.spectrum_c);
    phi.emplace_back();
    for (double omega : grid)
      phi.back().push_back(SpectrumAtRadS(bound.spectrum_c, omega, data.sampling_period_s));
  }
  if (!bounds.empty()) mat.Write(Row("power_bounds", bounds));
  if (SameLength(u) && SameLength(y)) {
    mat.Write(Text("y_source", data.y_source));
    mat.Write(Matrix("u", Columns(u)));
    mat.Write(Matrix("y", Columns(y)));
  }
  // Every bound of a design or experiment has a spectrum; a simulate job has none.
  if (SameLength(c) && c.size() == data.bounds.size()) {
    mat.Write(DoubleMatrix("omega_rad_s", grid.size(), 1, grid.data()));
    mat.Write(Matrix("phi_u", Columns(phi)));
    mat.Write(Matrix("spectrum_c", Columns(c)));
  }
  if (!data.estimates.empty()) {
    Eigen::MatrixXd estimates(static_cast<Eigen::Index>(data.estimates.size()),
                              static_cast<Eigen::Index>(data.theta0.size()));
    std::vector<double> estimate_bounds, runs;
    for (std::size_t r = 0; r < data.estimates.size(); ++r) {
      const ExportEstimate& estimate = data.estimates[r];
      Require(estimate.theta.size() == data.theta0.size(), "result.estimates",
              "every θ̂ must have as many entries as theta0");
      for (std::size_t i = 0; i < estimate.theta.size(); ++i)
        estimates(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = estimate.theta[i];
      estimate_bounds.push_back(BoundOrNan(estimate.power_bound));
      runs.push_back(estimate.run);
    }
    mat.Write(Matrix("estimates", estimates));
    mat.Write(DoubleMatrix("estimates_power_bound", estimate_bounds.size(), 1, estimate_bounds.data()));
    mat.Write(DoubleMatrix("estimates_run", runs.size(), 1, runs.data()));
  }
  if (data.identified) WriteIdentified(data, mat);
}

}  // namespace foid::client
