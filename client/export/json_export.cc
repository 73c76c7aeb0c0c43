#include "client/export/json_export.h"

#include "core/job/json_matrix.h"

namespace foid::client {
namespace {

nlohmann::json ModelJson(const ExportModel& model) {
  return {{"num", model.num}, {"den", model.den}, {"dt", model.dt},
          {"A", MatrixJson(model.a)}, {"B", MatrixJson(model.b)},
          {"C", MatrixJson(model.c)}, {"D", model.d}};
}

}  // namespace

nlohmann::json ExportModelsJson(const ExportData& data) {
  nlohmann::json discrete = ModelJson(data.discrete);
  discrete.update({{"nk", data.delay}, {"b", data.oe_b}, {"f", data.oe_f}});
  return {{"continuous", ModelJson(data.continuous)}, {"discrete", discrete}};
}

}  // namespace foid::client
