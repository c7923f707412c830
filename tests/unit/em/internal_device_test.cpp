// The internal device's scripted outcomes: taken in order per action, and
// what is left is reported by remaining() (the sensing script's unused lines).
#include <gtest/gtest.h>

#include "em/internal_device.hpp"

namespace indigologd::em {
namespace {

ActionOrder sensing(const std::string& action) {
    ActionOrder order;
    order.device = InternalDevice::kName;
    order.action = action;
    order.code = action;
    order.sensing = true;
    return order;
}

TEST(InternalDevice, OutcomesInOrderAndWhatRemains) {
    InternalDevice device;
    device.add_outcome("check_pot", "'very low'");
    device.add_outcome("check_pot", "full");
    device.add_outcome("scan(a, b)", "f(x,y)");
    EXPECT_EQ(device.execute(sensing("check_pot")).outcome, "'very low'");
    EXPECT_EQ(device.execute(sensing("scan(a,b)")).outcome, "f(x,y)");
    const auto left = device.remaining();
    ASSERT_EQ(left.size(), 1u);
    EXPECT_EQ(left.at("check_pot"), 1u);
    EXPECT_EQ(device.execute(sensing("check_pot")).outcome, "full");
    EXPECT_TRUE(device.remaining().empty());
    EXPECT_EQ(device.execute(sensing("check_pot")).outcome, "failed");
}

}  // namespace
}  // namespace indigologd::em
