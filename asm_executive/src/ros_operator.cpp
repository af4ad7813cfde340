/// @file ros_operator.cpp
/// Operator console over topics.
#include "ros_operator.h"

#include <asm_msgs/OperatorRequest.h>

namespace asm_executive
{
RosOperator::RosOperator(ros::NodeHandle& pnh, const ComponentMap& components)
    : components_(components)
{
  request_pub_ = pnh.advertise<asm_msgs::OperatorRequest>("operator_request", 1, true);
  decision_sub_ = pnh.subscribe("operator_decision", 10, &RosOperator::onDecision, this);
}

void RosOperator::request(const DecisionContext& context)
{
  asm_msgs::OperatorRequest m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = "world";
  m.request_id = context.request_id;
  m.reason = context.reason;
  m.failure = failureTypeName(context.failure.type);
  m.failure_description = context.failure.describe();
  m.history = context.failure.history;
  m.step = context.step;
  m.component_id = context.component_id;
  m.installed = components_.ids(context.installed);
  m.carried = components_.id(context.carried);
  m.braced = components_.id(context.braced);
  m.robot_pose_known = context.has_robot_pose;
  m.robot_pose = toPose2D(context.robot_pose);
  pending_ = context.request_id > 0 ? context.request_id : 1;
  decision_ = Decision::pending();
  ROS_WARN("executive: operator decision needed (request %d): %s", m.request_id, m.reason.c_str());
  request_pub_.publish(m);
}

Decision RosOperator::poll()
{
  if (decision_.kind == DecisionKind::PENDING)
    return decision_;
  Decision d = decision_;
  decision_ = Decision::pending();
  pending_ = 0;
  asm_msgs::OperatorRequest done;  // the latched request is answered: replace it
  done.header.stamp = ros::Time::now();
  done.withdrawn = true;
  request_pub_.publish(done);
  return d;
}

void RosOperator::cancel()
{
  if (pending_ == 0)
    return;
  pending_ = 0;
  decision_ = Decision::pending();
  asm_msgs::OperatorRequest m;
  m.header.stamp = ros::Time::now();
  m.withdrawn = true;
  m.reason = "withdrawn: the assembly was halted";
  request_pub_.publish(m);
}

void RosOperator::onDecision(const asm_msgs::OperatorDecision::ConstPtr& msg)
{
  if (pending_ == 0)
  {
    ROS_WARN("executive: operator decision ignored: no request is pending");
    return;
  }
  if (msg->request_id != 0 && msg->request_id != pending_)
  {
    ROS_WARN("executive: operator decision for request %d ignored (pending: %d)", msg->request_id,
             pending_);
    return;
  }
  switch (msg->decision)
  {
    case asm_msgs::OperatorDecision::RETRY:
      decision_ = Decision::retry();
      break;
    case asm_msgs::OperatorDecision::DONE_BY_HAND:
    {
      std::vector<std::string> unknown;
      decision_ =
          Decision::doneByHand(components_.indices(msg->installed, &unknown),
                               components_.index(msg->carried), components_.index(msg->braced));
      for (const std::string& u : unknown)
        ROS_WARN("executive: operator decision: unknown component id '%s' ignored", u.c_str());
      break;
    }
    case asm_msgs::OperatorDecision::ABORT:
      decision_ = Decision::abort(msg->note.empty() ? "operator abort" : msg->note);
      break;
    default:
      ROS_WARN("executive: operator decision %d unknown: ignored", msg->decision);
      return;
  }
  if (!msg->note.empty())
    decision_.note = msg->note;
  ROS_INFO("executive: operator decided %s", decisionKindName(decision_.kind));
}

}  // namespace asm_executive
