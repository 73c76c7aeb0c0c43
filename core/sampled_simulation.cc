#include "core/sampled_simulation.h"
