#include "harness/validate/validator.h"

#include <algorithm>

namespace phongcheck {
namespace {

const ActiveVariable* findByName(const std::vector<ActiveVariable>& list, const std::string& name) {
  auto it = std::find_if(list.begin(), list.end(), [&](const ActiveVariable& v) { return v.name == name; });
  return it == list.end() ? nullptr : &*it;
}

}  // namespace

const ActiveVariable* ProgramInterface::findAttribute(const std::string& name) const { return findByName(attributes, name); }
const ActiveVariable* ProgramInterface::findUniform(const std::string& name) const { return findByName(uniforms, name); }

}  // namespace phongcheck
