// Low-latency callback servicing for the lockstep step loop.
//
// On a virtual machine an idle vCPU halts, and waking it for the next message (a Command for the
// sim, a step's transition for the learner) costs tens to hundreds of microseconds per hop; in
// lockstep the next message normally comes well within a millisecond. So after each callback the
// waiting thread first polls the queue (yielding the CPU to any other runnable thread on each
// turn) for up to `poll_s` seconds, and only then blocks. poll_s = 0 is plain ros::spin
// behaviour. The cost is at most poll_s of a core per message that does not come, and polling
// pays only while the polling thread has a core to itself. Measured on the 2-core machine
// (hand_pen, scripts/ros_vs_inprocess.sh): the learner polling for one lockstep sim, 420 -> 480
// env steps/s; the sim polling too, only ~450 (the teacher node loses its time); the learner's two
// threads polling for two sims, 720 -> 520. So the nodes default to 0 and train.launch turns it
// on (2 ms) for the learner of one lockstep sim only.
#pragma once
#include <ros/callback_queue.h>
#include <ros/publisher.h>

namespace tgrl_ros {

/// Services `q` until ros::ok() is false, polling for up to `poll_s` after each callback.
void spin_polling(ros::CallbackQueue& q, double poll_s);

/// One wait: true once a callback of `q` was called, polling for up to `poll_s` and then blocking
/// for up to `block_s`; false if nothing came.
bool call_one_polling(ros::CallbackQueue& q, double poll_s, double block_s);

/// Waits (10 ms sleeps) until `pub` has at least `n` connected subscribers; false if `timeout_s`
/// passed or ROS shut down first. (sim_node's ~wait_for_teacher, learner_node's
/// ~wait_for_stats_subscribers.)
bool wait_for_subscribers(const ros::Publisher& pub, uint32_t n, double timeout_s);

}  // namespace tgrl_ros
