// The DDS message types (idlc's C structs from ros_msgs.idl and hanav_msgs.idl) and their topic
// descriptors: MessageType<T>::descriptor() and ::name() (the DDS type name ROS 2 uses).
#pragma once

#include <dds/dds.h>

#include "hanav_msgs.h"
#include "ros_msgs.h"

namespace hanav::dds {

template <class T>
struct MessageType;  // specialised below for every message hanav reads or writes

#define HANAV_DDS_MESSAGE(C_TYPE)                                                          \
  template <>                                                                              \
  struct MessageType<C_TYPE> {                                                             \
    static const dds_topic_descriptor_t* descriptor() { return &C_TYPE##_desc; }           \
    static const char* name() { return C_TYPE##_desc.m_typename; }                        \
  }

HANAV_DDS_MESSAGE(std_msgs_msg_dds__String_);
HANAV_DDS_MESSAGE(geometry_msgs_msg_dds__Twist_);
HANAV_DDS_MESSAGE(geometry_msgs_msg_dds__TwistStamped_);
HANAV_DDS_MESSAGE(geometry_msgs_msg_dds__PoseStamped_);
HANAV_DDS_MESSAGE(nav_msgs_msg_dds__Path_);
HANAV_DDS_MESSAGE(nav_msgs_msg_dds__Odometry_);
HANAV_DDS_MESSAGE(nav_msgs_msg_dds__OccupancyGrid_);
HANAV_DDS_MESSAGE(visualization_msgs_msg_dds__MarkerArray_);
HANAV_DDS_MESSAGE(hanav_msgs_msg_dds__TrackedHumans_);
HANAV_DDS_MESSAGE(hanav_msgs_msg_dds__PlannerStatus_);

#undef HANAV_DDS_MESSAGE

}  // namespace hanav::dds
