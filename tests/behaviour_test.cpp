#include <gtest/gtest.h>

#include "replays/behaviour.hpp"
