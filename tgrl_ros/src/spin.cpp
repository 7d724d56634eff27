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

void spin_polling(ros::CallbackQueue& q, double poll_s) {
  bool hot = false;  // poll only right after a callback (an idle node blocks)
  while (ros::ok()) hot = call_one_polling(q, hot ? poll_s : 0.0, 0.1);
}

}  // namespace tgrl_ros
