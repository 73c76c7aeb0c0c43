#include "core/job/placement_section.h"

#include <tuple>

#include "core/invalid_argument.h"

namespace foid {
namespace {

using nlohmann::json;

// Ids are daemon-chosen (16 hex characters for a job, a daemon id of at most 64): 128 bounds a
// hostile one without refusing any real one.
constexpr std::size_t kMaximumIdLength = 128;

std::string ReadId(JsonObjectReader& reader, const std::string& key) {
  std::string id = reader.String(key);
  Require(!id.empty() && id.size() <= kMaximumIdLength, reader.PathOf(key),
          "must be a non-empty id of at most 128 characters");
  return id;
}

int ReadCount(const json& unit, const std::string& path, const char* key, int minimum) {
  const auto it = unit.find(key);
  Require(it != unit.end() && it->is_number_integer(), path + "." + key, "must be an integer");
  Require(*it >= minimum && *it <= 1'000'000'000, path + "." + key,
          "must be from " + std::to_string(minimum) + " to 10^9");
  return it->get<int>();
}

JobPart ReadPart(JsonObjectReader part) {
  JobPart read;
  read.parent_job = ReadId(part, "job");
  read.coordinator = ReadId(part, "coordinator");
  const std::int64_t index = part.Integer("index");
  Require(index >= 0 && index <= kMaximumPartUnits, part.PathOf("index"),
          "must be from 0 to 100000");
  read.index = static_cast<int>(index);
  const json& units = part.Value("units");
  const std::string path = part.PathOf("units");
  Require(units.is_array() && !units.empty() &&
              units.size() <= static_cast<std::size_t>(kMaximumPartUnits),
          path, "must be an array of 1 to 100000 units");
  for (std::size_t i = 0; i < units.size(); ++i) {
    const std::string unit_path = path + "[" + std::to_string(i) + "]";
    Require(units[i].is_object() && units[i].size() == 3, unit_path,
            "must be {bound_index, first_run, run_count}");
    PartUnit unit{ReadCount(units[i], unit_path, "bound_index", 0),
                  ReadCount(units[i], unit_path, "first_run", 0),
                  ReadCount(units[i], unit_path, "run_count", 1)};
    if (!read.units.empty()) {
      const PartUnit& last = read.units.back();
      // Ordered and disjoint: a part cannot name one block twice (work is bounded by the plan).
      Require(std::tie(unit.bound_index, unit.first_run) >
                      std::tie(last.bound_index, last.first_run) &&
                  (unit.bound_index > last.bound_index ||
                   unit.first_run >= last.first_run + last.run_count),
              unit_path, "units must be in plan order and must not overlap");
    }
    read.units.push_back(unit);
  }
  part.Finish();
  return read;
}

}  // namespace

PlacementSpec ReadPlacementSection(JsonObjectReader placement) {
  PlacementSpec spec;
  if (placement.Has("spread")) {
    const json& spread = placement.Value("spread");
    Require(spread.is_boolean(), placement.PathOf("spread"), "must be true or false");
    spec.spread = spread.get<bool>();
  }
  if (placement.Has("part")) spec.part = ReadPart(placement.Object("part"));
  Require(!(spec.spread && spec.part), placement.PathOf("part"),
          "a part is never spread again (give spread or part, not both)");
  placement.Finish();
  return spec;
}

}  // namespace foid
