// Explicit instantiations declared in vereshchagin/precompiled.hpp: HybridDynamics and
// singularityReport with this policy, for double.

#include "vereshchagin/precompiled.hpp"  // its extern declarations keep the other groups out of this file

namespace vereshchagin {
VERESHCHAGIN_SOLVER_FOR_DOUBLE(template, Rrqr<double>)
}  // namespace vereshchagin
