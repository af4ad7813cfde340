/// @file ros_operator.h
/// The core's OperatorInterface over two topics: requests are published latched on
/// `~operator_request` (asm_msgs/OperatorRequest), decisions arrive on `~operator_decision`
/// (asm_msgs/OperatorDecision). Nothing blocks: poll() returns the decision once it arrived.
#pragma once

#include <asm_msgs/OperatorDecision.h>
#include <ros/ros.h>

#include "asm_executive/operator_interface.h"
#include "ros_conversions.h"

namespace asm_executive
{
/// Operator console client.
class RosOperator : public OperatorInterface
{
 public:
  /// Topics under `pnh`; `components` maps ids (must outlive it).
  RosOperator(ros::NodeHandle& pnh, const ComponentMap& components);

  void request(const DecisionContext& context) override;
  Decision poll() override;
  void cancel() override;

 private:
  void onDecision(const asm_msgs::OperatorDecision::ConstPtr& msg);

  const ComponentMap& components_;
  ros::Publisher request_pub_;
  ros::Subscriber decision_sub_;
  int pending_ = 0;  ///< request id awaiting a decision (0: none)
  Decision decision_;
};

}  // namespace asm_executive
