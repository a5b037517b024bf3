#include "slvm/vm/profile_hints.h"

namespace slvm::vm {

std::vector<ProfileHint> FindHints(const ShaderProfile&) { return {}; }

} // namespace slvm::vm
