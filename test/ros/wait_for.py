"""Test helper for the Python rostest nodes (as wait_for.h for the C++ ones)."""
import rospy


def wait_for(pred, what, timeout_s):
    """Returns once pred() holds (rospy's threads fill what it reads); AssertionError(what) after
    timeout_s, which guards against a hang only."""
    end = rospy.get_time() + timeout_s
    while not rospy.is_shutdown() and not pred() and rospy.get_time() < end:
        rospy.sleep(0.05)
    if not pred():
        raise AssertionError(what)
