// Explicit instantiations declared in vereshchagin/precompiled.hpp: what every coupling policy and
// every singularity report share (the policy-independent core), for double.

#include "vereshchagin/precompiled.hpp"  // its extern declarations keep the other groups out of this file

namespace vereshchagin {
VERESHCHAGIN_POLICY_CORE_FOR_DOUBLE(template)
}  // namespace vereshchagin
