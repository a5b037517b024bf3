#include "reyes/known_options.h"

namespace reyes {
namespace {

struct Known {
  rib::RequestId request;
  std::string_view category;
  std::string_view parameter;
};

constexpr Known kKnown[] = {
#define KNOWN(request, category, parameter, reader) {rib::RequestId::request, category, parameter},
#include "reyes/known_options.def"
#undef KNOWN
};

}  // namespace

bool IsKnownCategory(rib::RequestId request, std::string_view category) {
  for (const Known& k : kKnown)
    if (k.request == request && k.category == category) return true;
  return false;
}

bool IsKnownParameter(rib::RequestId request, std::string_view category, std::string_view name) {
  for (const Known& k : kKnown)
    if (k.request == request && k.category == category && !k.parameter.empty() &&
        (k.parameter == "*" || k.parameter == name))
      return true;
  return false;
}

}  // namespace reyes
