#!/usr/bin/python3
"""Reads a climbcover bag back with Debian's python3-rosbag (an independent
reader of the format and of the message definitions) and prints what the
tests compare, as JSON: per topic its type and message count, every pose
of /climbcover/path, the first and last /climbcover/track poses with their
stamps, the markers of /climbcover/segments, and the skin marker's sizes.
Run with /usr/bin/python3: Debian's rosbag is not installed for other Pythons."""
import json
import sys

import rosbag


def pose(p):
    return [p.position.x, p.position.y, p.position.z,
            p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w]


def main(path):
    out = {"topics": {}, "track": []}
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info()
        for topic, t in info.topics.items():
            out["topics"][topic] = {"type": t.msg_type, "count": t.message_count}
        for topic, msg, stamp in bag.read_messages():
            if topic == "/climbcover/path":
                out["path_frame"] = msg.header.frame_id
                out["path"] = [pose(p.pose) for p in msg.poses]
                out["path_pose_frames"] = sorted({p.header.frame_id for p in msg.poses})
            elif topic == "/climbcover/segments":
                out["segments"] = [{"ns": m.ns, "id": m.id, "type": m.type, "points": len(m.points),
                                    "frame": m.header.frame_id,
                                    "colour": [m.color.r, m.color.g, m.color.b, m.color.a]}
                                   for m in msg.markers]
            elif topic in ("/climbcover/skin", "/climbcover/unscanned"):
                out[topic.split("/")[-1]] = {"type": msg.type, "points": len(msg.points), "colors": len(msg.colors),
                                             "frame": msg.header.frame_id}
            elif topic == "/climbcover/track":
                out["track"].append([stamp.to_sec(), msg.header.stamp.to_sec()] + pose(msg.pose))
    track = out.pop("track")
    out["track_first"] = track[0] if track else None
    out["track_last"] = track[-1] if track else None
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main(sys.argv[1])
