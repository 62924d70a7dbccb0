// Placeholder until core/edit lands.
#include "core/edit/editor.hpp"
