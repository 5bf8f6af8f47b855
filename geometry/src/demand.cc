#include "actpoly/geometry/demand.h"

#include <stdexcept>
#include <string>

namespace actpoly::internal {

void DemandFailed(const char* condition, const char* file, int line) {
  throw std::logic_error(std::string("actpoly internal error: ACTPOLY_DEMAND(") + condition + ") failed at " + file +
                         ":" + std::to_string(line));
}

}  // namespace actpoly::internal
