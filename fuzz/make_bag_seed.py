#!/usr/bin/env python3
"""Writes the first messages of a real bag into a small bag (a fuzz seed).

A byte prefix of a bag is useless as a seed: rosbag_storage opens bags through the index at
their end, so a cut copy is refused at once. This copies the first few radar scans, with the IMU
and trigger messages between them, into a new, indexed bag of a few tens of KiB, with a small
chunk size so the seed holds several chunks. Uses Debian's python3-rosbag (scripts/install-deps.sh).

usage: make_bag_seed.py <input.bag> <output.bag> [radar scans, default 3]
"""
import sys

import rosbag


def main():
    src, dst = sys.argv[1], sys.argv[2]
    scans = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    radar = "/ti_mmwave/radar_scan_pcl"
    keep = {radar, "/sensor_platform/imu", "/sensor_platform/radar_right/trigger"}
    seen = 0
    with rosbag.Bag(src) as bag_in, rosbag.Bag(dst, "w", chunk_threshold=8192) as bag_out:
        for topic, msg, t in bag_in.read_messages(raw=True):
            if topic not in keep:
                continue
            if topic == "/sensor_platform/imu" and seen == 0:
                continue  # the IMU runs at 200 Hz: start at the first scan to keep the seed small
            bag_out.write(topic, msg, t, raw=True)
            if topic == radar:
                seen += 1
                if seen >= scans:
                    break


if __name__ == "__main__":
    main()
