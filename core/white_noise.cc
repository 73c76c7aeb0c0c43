#include "core/white_noise.h"
