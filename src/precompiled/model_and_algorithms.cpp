// Explicit instantiations declared in vereshchagin/precompiled.hpp: the model builder, the random
// models, chains and subtrees, and the algorithms, for double.

#include "vereshchagin/precompiled.hpp"  // its extern declarations keep the other groups out of this file

namespace vereshchagin {
VERESHCHAGIN_MODEL_AND_ALGORITHMS_FOR_DOUBLE(template)
}  // namespace vereshchagin
