#!/usr/bin/python3
"""Writes the ROS 1 bags the recording tests read, with Debian's python3-rosbag (an independent
writer). Run with Debian's /usr/bin/python3: write_test_bags.py OUT_DIR

Every LiDAR message i (0-based) holds POINTS points; point j of message i is
  x = 2 + 0.01 i + 0.001 j,  y = -0.002 j,  z = 0.5 + 0.01 i  (float32)
  reflectivity = j % 256, tag = j % 7, line = j % 6, offset_time = 1000 j ns
with timebase = T0 + i * PERIOD; the tests compute the same values.
"""
import struct
import sys

import genpy
import genpy.dynamic
import rosbag
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import PointCloud2, PointField

T0 = 1_700_000_000_000_000_000  # ns
PERIOD = 100_000_000
POINTS = 240
MESSAGES = 12

HEADER = """MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id
"""
SEP = "=" * 80 + "\n"

CUSTOM_CURRENT = """# Livox publish pointcloud msg format.
Header header             # ROS standard message header
uint64 timebase           # The time of first point
uint32 point_num          # Total number of pointclouds
uint8  lidar_id           # Lidar device id number
uint8[3]  rsvd            # Reserved use
CustomPoint[] points      # Pointcloud data
""" + SEP + HEADER + SEP + """MSG: livox_ros_driver/CustomPoint
# Livox costom pointcloud format.
uint32 offset_time      # offset time relative to the base time
float32 x               # X axis, unit:m
float32 y               # Y axis, unit:m
float32 z               # Z axis, unit:m
uint8 reflectivity      # reflectivity, 0~255
uint8 tag               # livox tag
uint8 line              # laser number in lidar
"""

# An older CustomPoint: no offset_time, no tag.
CUSTOM_OLD = """Header header
uint64 timebase
uint32 point_num
uint8  lidar_id
uint8[3]  rsvd
CustomPoint[] points
""" + SEP + HEADER + SEP + """MSG: livox_ros_driver/CustomPoint
float32 x
float32 y
float32 z
uint8 reflectivity
uint8 line
"""

# A CustomMsg with an extra timestep after timebase.
CUSTOM_TIMESTEP = """Header header
uint64 timebase
uint32 timestep
uint32 point_num
uint8  lidar_id
uint8[3]  rsvd
CustomPoint[] points
""" + SEP + HEADER + SEP + """MSG: livox_ros_driver/CustomPoint
uint32 offset_time
float32 x
float32 y
float32 z
uint8 reflectivity
uint8 tag
uint8 line
"""


def classes(text):
    return genpy.dynamic.generate_dynamic("livox_ros_driver/CustomMsg", text)


def time_of(ns):
    return genpy.Time(ns // 1_000_000_000, ns % 1_000_000_000)


def point_values(i, j):
    return (2 + 0.01 * i + 0.001 * j, -0.002 * j, 0.5 + 0.01 * i)


def custom_message(types, i, old=False, timestep=False):
    msg = types["livox_ros_driver/CustomMsg"]()
    pt = types["livox_ros_driver/CustomPoint"]
    base = T0 + i * PERIOD
    msg.header.seq = i
    msg.header.stamp = time_of(base)
    msg.header.frame_id = "livox_frame"
    msg.timebase = base
    if timestep:
        msg.timestep = 4167
    msg.point_num = POINTS
    msg.lidar_id = 0
    msg.rsvd = [0, 0, 0]
    for j in range(POINTS):
        p = pt()
        p.x, p.y, p.z = point_values(i, j)
        p.reflectivity = j % 256
        p.line = j % 6
        if not old:
            p.offset_time = 1000 * j
            p.tag = j % 7
        msg.points.append(p)
    return msg, base


def write_custom(path, text, compression="none", chunk=20_000, old=False, timestep=False,
                 mocap=False, topic="/livox/lidar"):
    types = classes(text)
    with rosbag.Bag(path, "w", compression=compression, chunk_threshold=chunk) as bag:
        for i in range(MESSAGES):
            msg, base = custom_message(types, i, old, timestep)
            # Received 2 ms after its last point, on a bag clock 1.5 s ahead of the LiDAR's.
            bag.write(topic, msg, time_of(base + 1000 * (POINTS - 1) + 1_502_000_000))
            if mocap:
                for k in range(10):
                    write_pose(bag, base + k * 10_000_000, i * 10 + k)


def write_pose(bag, stamp_ns, n):
    p = PoseStamped()
    p.header.seq = n
    # The truth's clock runs 0.25 s behind the LiDAR's; received 1 ms later, bag clock as above.
    p.header.stamp = time_of(stamp_ns - 250_000_000)
    p.header.frame_id = "world"
    p.pose.position.x = 1.0 + 0.1 * n
    p.pose.position.y = 2.0
    p.pose.position.z = 3.0
    p.pose.orientation.w = 1.0
    bag.write("/vrpn_client_node/uav/pose", p, time_of(stamp_ns + 1_501_000_000))


def cloud_message(i):
    base = T0 + i * PERIOD
    c = PointCloud2()
    c.header.seq = i
    c.header.stamp = time_of(base)
    c.header.frame_id = "livox_frame"
    c.height = 1
    c.width = POINTS
    # livox_ros_driver's layout: x y z intensity (float32), tag line (uint8), timestamp (float64).
    c.fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
                PointField("z", 8, PointField.FLOAT32, 1),
                PointField("intensity", 12, PointField.FLOAT32, 1),
                PointField("tag", 16, PointField.UINT8, 1), PointField("line", 17, PointField.UINT8, 1),
                PointField("timestamp", 18, PointField.FLOAT64, 1)]
    c.is_bigendian = False
    c.point_step = 26
    c.row_step = 26 * POINTS
    data = bytearray()
    for j in range(POINTS):
        x, y, z = point_values(i, j)
        data += struct.pack("<ffffBBd", x, y, z, float(j % 256), j % 7, j % 6,
                            float(base + 1000 * j))
    c.data = bytes(data)
    c.is_dense = True
    return c, base


def write_cloud(path):
    with rosbag.Bag(path, "w", compression="lz4", chunk_threshold=100_000) as bag:
        for i in range(MESSAGES):
            c, base = cloud_message(i)
            bag.write("/livox/points", c, time_of(base + PERIOD))


def main():
    out = sys.argv[1]
    write_custom(out + "/custom_none.bag", CUSTOM_CURRENT, "none", mocap=True)
    write_custom(out + "/custom_bz2.bag", CUSTOM_CURRENT, "bz2")
    write_custom(out + "/custom_lz4.bag", CUSTOM_CURRENT, "lz4")
    write_custom(out + "/custom_old.bag", CUSTOM_OLD, "lz4", old=True)
    write_custom(out + "/custom_timestep.bag", CUSTOM_TIMESTEP, "bz2", timestep=True)
    write_cloud(out + "/cloud.bag")
    # A recorder that died: the bytes on disk before close() (no index, the last chunk open).
    for compression in ("none", "lz4"):
        types = classes(CUSTOM_CURRENT)
        bag = rosbag.Bag(out + "/crash_" + compression + ".bag", "w", compression=compression,
                         chunk_threshold=20_000)
        for i in range(MESSAGES):
            msg, base = custom_message(types, i)
            bag.write("/livox/lidar", msg, time_of(base + PERIOD))
        bag._file.flush()
        with open(out + "/crash_" + compression + ".bag", "rb") as f:
            crashed = f.read()
        bag.close()
        with open(out + "/crash_" + compression + ".bag", "wb") as f:
            f.write(crashed)
    # Two LiDAR topics: a user must choose one.
    types = classes(CUSTOM_CURRENT)
    with rosbag.Bag(out + "/two_lidars.bag", "w") as bag:
        for i in range(3):
            msg, base = custom_message(types, i)
            bag.write("/avia/livox/lidar", msg, time_of(base + PERIOD))
            c, _ = cloud_message(i)
            bag.write("/ouster/points", c, time_of(base + PERIOD))
    # No LiDAR topic at all.
    with rosbag.Bag(out + "/mocap_only.bag", "w") as bag:
        for k in range(5):
            write_pose(bag, T0 + k * 10_000_000, k)


if __name__ == "__main__":
    main()
