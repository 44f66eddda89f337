#include "clumpflow/drag/shape_factors.hpp"

#include "clumpflow/drag/argument_checks.hpp"

namespace clumpflow::drag {

void check_sphericity(std::string_view function, double sphericity) {
  require_open_closed_unit_interval(function, "sphericity", sphericity);
}

void check_crosswise_sphericity(std::string_view function, double crosswise_sphericity) {
  require_positive(function, "crosswise_sphericity", crosswise_sphericity);
}

void check_lengthwise_sphericity(std::string_view function, double lengthwise_sphericity) {
  require_positive(function, "lengthwise_sphericity", lengthwise_sphericity);
}

}  // namespace clumpflow::drag
