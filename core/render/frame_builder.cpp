// Placeholder until core/render lands.
#include "core/render/frame_builder.hpp"
