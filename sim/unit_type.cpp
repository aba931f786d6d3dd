#include "sim/unit_type.hpp"

namespace micro3d {

int find_unit_type(const UnitCatalog& catalog, const std::string& name) {
  for (std::size_t i = 0; i < catalog.size(); ++i)
    if (catalog[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace micro3d
