// How the stack writes a double into YAML it reads back (a board file, the parameters the
// simulator's scenario gives the stack), once.
#pragma once

#include <string>

namespace landing_geometry {

// A YAML float scalar that reads back as written: 15 significant digits (a scenario's
// decimal values survive), and always a decimal point or exponent, so that 1.0 stays a
// float where the reader's type depends on it ("1.0", "0.38", "1e-07").
std::string yamlFloat(double value);

}  // namespace landing_geometry
