#!/usr/bin/python3
"""Converts a capture of Horizon data packets (type 2, timestamp type 0, Ethernet/IPv4/UDP as
`uavtrack sim` writes them) into a ROS 1 bag of livox_ros_driver/CustomMsg, as livox_ros_driver
publishes them: one message per PERIOD_MS of points, (0, 0, 0) returns left out, coordinates in
float32 metres, offset_time from the message's timebase. Written with Debian's python3-rosbag.
With --truth-in and --truth-topic, the truth (TUM, sensor frame) is also written as
geometry_msgs/PoseStamped after the world-to-sensor transform's inverse, so that the bag holds
motion capture in a world frame.

pcap_to_custom_bag.py IN.pcap OUT.bag PERIOD_MS COMPRESSION [TRUTH.tum TOPIC X Y Z QX QY QZ QW]
"""
import struct
import sys

import genpy
import genpy.dynamic
import numpy as np
import rosbag
from geometry_msgs.msg import PoseStamped

from write_test_bags import CUSTOM_CURRENT

DEFINITION = CUSTOM_CURRENT  # livox_ros_driver's CustomMsg as a bag stores it
TYPE = "livox_ros_driver/CustomMsg"
RECORD = np.dtype([("x", "<i4"), ("y", "<i4"), ("z", "<i4"), ("refl", "u1"), ("tag", "u1")])
POINT = np.dtype([("offset_time", "<u4"), ("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                  ("refl", "u1"), ("tag", "u1"), ("line", "u1")])
INTERVAL_NS = 4167


def packets(path):
    data = open(path, "rb").read()
    magic = struct.unpack_from("<I", data, 0)[0]
    assert magic in (0xA1B2C3D4, 0xA1B23C4D), "a little-endian classic pcap"
    at = 24
    while at + 16 <= len(data):
        incl = struct.unpack_from("<I", data, at + 8)[0]
        frame = data[at + 16:at + 16 + incl]
        at += 16 + incl
        payload = frame[42:]
        if len(payload) < 18 or payload[9] != 2:
            continue
        yield struct.unpack_from("<Q", payload, 10)[0], np.frombuffer(payload[18:], RECORD)


def time_of(ns):
    return genpy.Time(ns // 1_000_000_000, ns % 1_000_000_000)


def main():
    src, out, period_ms, compression = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    period = period_ms * 1_000_000
    pytype = genpy.dynamic.generate_dynamic(TYPE, DEFINITION)[TYPE]
    times, records = [], []
    for t, recs in packets(src):
        times.append(t + INTERVAL_NS * np.arange(len(recs), dtype=np.int64))
        records.append(recs)
    t_all = np.concatenate(times)
    r_all = np.concatenate(records)
    keep = (r_all["x"] != 0) | (r_all["y"] != 0) | (r_all["z"] != 0)
    t_all, r_all = t_all[keep], r_all[keep]
    seq = 0
    with rosbag.Bag(out, "w", compression=compression) as bag:
        start = (int(t_all[0]) // period) * period
        while start <= int(t_all[-1]):
            sel = (t_all >= start) & (t_all < start + period)
            t, r = t_all[sel], r_all[sel]
            start += period
            if len(t) == 0:
                continue
            base = int(t[0])
            pts = np.zeros(len(t), POINT)
            pts["offset_time"] = (t - base).astype(np.uint32)
            pts["x"] = r["x"] / 1000.0
            pts["y"] = r["y"] / 1000.0
            pts["z"] = r["z"] / 1000.0
            pts["refl"] = r["refl"]
            pts["tag"] = r["tag"]
            frame = b"livox_frame"
            body = struct.pack("<III", seq, base // 1_000_000_000, base % 1_000_000_000)
            body += struct.pack("<I", len(frame)) + frame
            body += struct.pack("<QIB3x", base, len(t), 0)
            body += struct.pack("<I", len(t)) + pts.tobytes()
            bag.write("/livox/lidar", (TYPE, body, pytype._md5sum, pytype),
                      time_of(int(t[-1]) + 2_000_000), raw=True)
            seq += 1
        if len(sys.argv) > 5:
            write_truth(bag, sys.argv[5], sys.argv[6], [float(v) for v in sys.argv[7:14]])


def write_truth(bag, tum, topic, xyzq):
    # world = T^-1 sensor, with T the world-to-sensor transform x y z qx qy qz qw.
    tx, ty, tz, qx, qy, qz, qw = xyzq
    rot = np.array([[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
                    [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
                    [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]])
    trans = np.array([tx, ty, tz])
    for n, line in enumerate(open(tum)):
        if not line.strip() or line.startswith("#"):
            continue
        v = line.split()
        sec, _, frac = v[0].partition(".")
        ns = int(sec) * 1_000_000_000 + int((frac + "000000000")[:9])
        world = rot.T @ (np.array([float(v[1]), float(v[2]), float(v[3])]) - trans)
        p = PoseStamped()
        p.header.seq = n
        p.header.stamp = time_of(ns)
        p.header.frame_id = "world"
        p.pose.position.x, p.pose.position.y, p.pose.position.z = world
        p.pose.orientation.w = 1.0
        bag.write(topic, p, time_of(ns + 2_000_000))  # the LiDAR messages also arrive 2 ms late


if __name__ == "__main__":
    main()
