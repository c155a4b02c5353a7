#!/usr/bin/env python3
"""What came of a lighting_steps.sh run: its lighting steps and adaptation events, how long after each step the
robot reported a new light or switched, and the reports and relearnings no step explains (more than 5 s after
every step): those are wrong."""
import json
import sys

events = json.load(open(sys.argv[1]))
events = events if isinstance(events, list) else events["events"]
shown = ("illumination.new_illumination", "illumination.switch", "illumination.not_confirmed",
         "illumination.learned", "learning.failed")
steps = [e["robot_time_s"] for e in events if e["source"] == "loop" and "lighting" in e["message"]]
for e in events:
    if e["source"] in shown or (e["source"] == "loop" and "lighting" in e["message"]):
        print("%8.1f %-32s %s" % (e["robot_time_s"], e["source"], e["message"][:150]))

def times(source):
    return sorted(e["robot_time_s"] for e in events if e["source"] == source)

new, learned, switched = times("illumination.new_illumination"), times("illumination.learned"), times("illumination.switch")
for step in steps:
    after = [t for t in sorted(new + switched) if t >= step]
    print("step at %.1f s: first new/switch %s" % (step, "%.1f s later" % (after[0] - step) if after else "never"))
unexplained = lambda ts: [round(t, 1) for t in ts if not any(0 <= t - s <= 5 for s in steps)]
print("wrong new_illumination reports:", unexplained(new))
print("wrong relearnings:", unexplained(learned))
print("looks that found a close-up:", len(times("illumination.not_confirmed")), "switches:", len(switched))
