#include "harness/grade/course_points.h"

#include "harness/suite/toml_reader.h"

#include <algorithm>
#include <cmath>

namespace phongcheck {

double CoursePoints::of(const std::string& stepId) const {
  const auto it = perStep.find(stepId);
  return it == perStep.end() ? kDefault : it->second;
}

double CoursePoints::earned(const StepResult& step) const {
  const double most = of(step.id);
  if (step.status == Status::Pass) return most;
  if (!partialCredit || step.status != Status::Fail || step.scenes.empty()) return 0.0;
  const auto passing = std::count_if(step.scenes.begin(), step.scenes.end(), [](const SceneResult& s) { return s.status == Status::Pass; });
  return most * double(passing) / double(step.scenes.size());
}

CoursePointsOrError loadCoursePoints(const std::filesystem::path& file, const Suite& suite) {
  CoursePointsOrError out;
  toml_reader::Reader r(file.string());
  const auto root = r.parseFile(file);
  if (!root) {
    out.errors = r.errors();
    return out;
  }
  r.allowOnly(*root, {"points", "partial_credit"});
  if (const auto* partial = root->get("partial_credit")) {
    if (const auto value = partial->value<bool>()) out.points.partialCredit = *value;
    else r.error(partial, "partial_credit is true or false");
  }
  if (const auto* node = root->get("points")) {
    const auto* table = node->as_table();
    if (!table) r.error(node, "[points] is a table of \"STEP\" = points");
    static const toml::table kNone;
    for (const auto& [id, value] : table ? *table : kNone) {
      const std::string step(id.str());
      if (!suite.find(step)) {
        r.error(&value, "[points] names no step of the ladder: '" + step + "' (`phongcheck steps` lists them)");
        continue;
      }
      const double points = r.number(&value, CoursePoints::kDefault);
      if (!std::isfinite(points) || points < 0 || points > 1e6) {
        r.error(&value, "[points] " + step + ": a number of points from 0 to 1000000");
        continue;
      }
      out.points.perStep[step] = points;
    }
  }
  out.errors = r.errors();
  return out;
}

}  // namespace phongcheck
