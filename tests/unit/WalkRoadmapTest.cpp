#include <gtest/gtest.h>
TEST(WalkRoadmap, Placeholder) {}
