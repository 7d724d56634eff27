#include "tgrl_ros/spin.hpp"

#include <thread>

#include <ros/ros.h>

namespace tgrl_ros {

bool call_one_polling(ros::CallbackQueue& q, double poll_s, double block_s) {
  if (poll_s > 0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(poll_s);
    do {
      if (q.callOne(ros::WallDuration(0)) == ros::CallbackQueue::Called) return true;
      std::this_thread::yield();
    } while (ros::WallTime::now() < end);
  }
  return q.callOne(ros::WallDuration(block_s)) == ros::CallbackQueue::Called;
}

bool wait_for_subscribers(const ros::Publisher& pub, uint32_t n, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (pub.getNumSubscribers() < n && ros::ok() && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
  return pub.getNumSubscribers() >= n;
}

void spin_polling(ros::CallbackQueue& q, double poll_s) {
  bool hot = false;  // poll only right after a callback (an idle node blocks)
  while (ros::ok()) hot = call_one_polling(q, hot ? poll_s : 0.0, 0.1);
}

}  // namespace tgrl_ros
