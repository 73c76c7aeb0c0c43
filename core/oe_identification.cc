#include "core/oe_identification.h"
