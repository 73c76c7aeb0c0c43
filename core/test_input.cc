#include "core/test_input.h"
