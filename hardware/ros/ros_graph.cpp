#include "ros_graph.h"

#include <geometry_msgs/PointStamped.h>
#ifdef INFOSEARCH_ROS_IMAGE_TRANSPORT
#include <image_transport/image_transport.h>
#endif
#include <ros/node_handle.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt64.h>

#include <utility>

namespace infosearch::ros_bridge {

class RosGraph::Impl {
public:
  explicit Impl(RosGraphCallbacks callbacks) : callbacks(std::move(callbacks)) {
    // Commands queue a few (the robot gets one at a time); the e-stop is latched so that a robot node connecting
    // later still gets the last state (docs/ros.md "Topics").
    swing = node.advertise<sensor_msgs::JointState>("swing", 4);
    reset = node.advertise<std_msgs::UInt64>("reset", 4);
    estop = node.advertise<std_msgs::Bool>("estop", 1, /*latch=*/true);
    frames = node.advertise<sensor_msgs::Image>("frames", 4);
    result = node.subscribe<std_msgs::String>("result", 16, [this](const std_msgs::String::ConstPtr& m) {
      if (this->callbacks.result) this->callbacks.result(m->data);
    });
    // Queue 1: only the newest image matters (docs/ros.md "Camera").
    const auto onImage = [this](const sensor_msgs::Image::ConstPtr& m) {
      auto copy = std::make_shared<RosImage>();
      copy->encoding = m->encoding;
      copy->width = m->width;
      copy->height = m->height;
      copy->step = m->step;
      copy->data = m->data;
      if (this->callbacks.image) this->callbacks.image(std::move(copy));
    };
#ifdef INFOSEARCH_ROS_IMAGE_TRANSPORT
    // Through image_transport, so a camera that publishes only a compressed transport works where its plugin is
    // installed; ~image_transport picks one (default raw).
    image =
        transport.subscribe("image", 1, boost::function<void(const sensor_msgs::Image::ConstPtr&)>(onImage),
                            ros::VoidPtr(), image_transport::TransportHints("raw", ros::TransportHints(), privateNode));
#else
    image = node.subscribe<sensor_msgs::Image>("image", 1, onImage);
#endif
    left = node.subscribe<geometry_msgs::PointStamped>(
        "left_hand", 1, [this](const geometry_msgs::PointStamped::ConstPtr& m) { hand(true, *m); });
    right = node.subscribe<geometry_msgs::PointStamped>(
        "right_hand", 1, [this](const geometry_msgs::PointStamped::ConstPtr& m) { hand(false, *m); });
    joints =
        node.subscribe<sensor_msgs::JointState>("joint_states", 1, [this](const sensor_msgs::JointState::ConstPtr& m) {
          if (this->callbacks.joints) this->callbacks.joints(m->position);
        });
  }

  void hand(bool isLeft, const geometry_msgs::PointStamped& m) {
    if (callbacks.hand) callbacks.hand(isLeft, {m.point.x, m.point.y, m.point.z});
  }

  RosGraphCallbacks callbacks;
  ros::NodeHandle node;
  ros::NodeHandle privateNode{"~"};
  ros::Publisher swing, reset, estop, frames;
  ros::Subscriber result, left, right, joints;
#ifdef INFOSEARCH_ROS_IMAGE_TRANSPORT
  image_transport::ImageTransport transport{node};
  image_transport::Subscriber image;
#else
  ros::Subscriber image;
#endif
};

RosGraph::RosGraph(RosGraphCallbacks callbacks) : m_impl(std::make_unique<Impl>(std::move(callbacks))) {}

RosGraph::~RosGraph() = default;

void RosGraph::publishSwing(std::uint64_t id, const std::vector<std::string>& names,
                            const std::vector<double>& values) {
  sensor_msgs::JointState swing;
  swing.header.stamp = ros::Time::now();
  swing.header.frame_id = std::to_string(id);
  swing.name = names;
  swing.position = values;
  m_impl->swing.publish(swing);
}

void RosGraph::publishReset(std::uint64_t id) {
  std_msgs::UInt64 request;
  request.data = id;
  m_impl->reset.publish(request);
}

void RosGraph::publishEstop(bool stopped) {
  std_msgs::Bool message;
  message.data = stopped;
  m_impl->estop.publish(message);
}

void RosGraph::publishFrame(const RosImage& image) {
  if (m_impl->frames.getNumSubscribers() == 0) return;  // the copy is the cost: only when someone listens
  sensor_msgs::Image message;
  message.header.stamp = ros::Time::now();
  message.header.frame_id = "camera";
  message.encoding = image.encoding;
  message.width = image.width;
  message.height = image.height;
  message.step = image.step;
  message.data = image.data;
  m_impl->frames.publish(message);
}

int RosGraph::frameSubscribers() const {
  return static_cast<int>(m_impl->frames.getNumSubscribers());
}

bool RosGraph::robotConnected() const {
  return m_impl->swing.getNumSubscribers() > 0 && m_impl->reset.getNumSubscribers() > 0 &&
         m_impl->result.getNumPublishers() > 0;
}

std::string RosGraph::name(Topic topic) const {
  switch (topic) {
    case Topic::Swing:
      return m_impl->swing.getTopic();
    case Topic::Reset:
      return m_impl->reset.getTopic();
    case Topic::Estop:
      return m_impl->estop.getTopic();
    case Topic::Result:
      return m_impl->result.getTopic();
    case Topic::Image:
      return m_impl->image.getTopic();
    case Topic::LeftHand:
      return m_impl->left.getTopic();
    case Topic::RightHand:
      return m_impl->right.getTopic();
    case Topic::Joints:
      return m_impl->joints.getTopic();
    case Topic::Frames:
      return m_impl->frames.getTopic();
  }
  return {};
}

}  // namespace infosearch::ros_bridge
