#!/usr/bin/env python3
"""Contact episodes of a run, from its result.h5 series: when the impactors touched the target, and
each impactor's velocity and spin when each contact ended (docs/validation.md section 5).

    scripts/contact_episodes.py out/a1/result.h5 [more result.h5 ...] [--min-flight 2e-6]
    scripts/contact_episodes.py --self-test

An angular particle can strike twice: the first corner's contact spins it up, and if it leaves still
moving down, the next corner strikes the crater's rim (a double impact). The summary's rebound is
the state at the run's end, after every contact; erosion studies also want the first impact's.

An episode is a run of samples with contact pairs (series contact/pairs, every 10 steps); it ends
once no pair is seen for at least --min-flight seconds of free flight (default 2 us, the shipped
scenes' end.after_contact), so a corner that chatters on the surface is one episode, not many. The
state at an episode's end is the first sample without a pair: in free flight (no gravity in these
scenes) velocity and spin stay what the contact left. The pairs are the world's: with several
impactors an episode is any impactor's contact.
"""
import argparse
import os
import sys


def read_series(path):
    """(times, pairs, {impactor index: (velocities, angular velocities)}) from a result.h5."""
    import h5py
    with h5py.File(path, "r") as f:
        ts = f["time_series"]
        t = list(ts["time"][:])
        pairs = list(ts["contact"]["pairs"][:])
        bodies = {}
        for name in ts:
            if name.startswith("impactor_"):
                g = ts[name]
                bodies[int(name.split("_")[1])] = ([list(v) for v in g["velocity"][:]],
                                                   [list(w) for w in g["angular_velocity"][:]])
    return t, pairs, bodies


def episodes(t, pairs, min_flight=2e-6):
    """[(start index, last contact index, end index)] of each contact episode; the end index is the
    first sample without a pair after it (the last sample if the run ended in contact)."""
    found, start, last = [], None, None
    for i, n in enumerate(pairs):
        if n > 0:
            if start is None:
                start = i
            last = i
        elif start is not None and t[i] - t[last] >= min_flight:
            found.append((start, last, last + 1))
            start = None
    if start is not None:  # still touching at the end, or flying for less than min_flight
        found.append((start, last, min(last + 1, len(t) - 1)))
    return found


def describe(path, min_flight=2e-6):
    """Each episode: start and end time (s), and per impactor the velocity and angular velocity at its end."""
    t, pairs, bodies = read_series(path)
    out = []
    for s, last, e in episodes(t, pairs, min_flight):
        out.append({"start": t[s], "end": t[last],
                    "impactors": {k: {"velocity": v[e], "angular_velocity": w[e]} for k, (v, w) in bodies.items()}})
    return out


def write_series(path, t, pairs, velocity, angular_velocity):
    """A result.h5 with only the series read_series reads, impactor 0's (for self-tests)."""
    import h5py
    with h5py.File(path, "w") as f:
        ts = f.create_group("time_series")
        ts["time"] = t
        ts.create_group("contact")["pairs"] = pairs
        g = ts.create_group("impactor_0")
        g["velocity"], g["angular_velocity"] = velocity, angular_velocity


def self_test():
    """A constructed series: contact 1-2.5 us, a chatter gap of 0.5 us, contact 3.5-4 us, flight to
    10 us, contact 10-12 us, flight to the end: two episodes at 2 us, three at 0.4 us."""
    import tempfile
    t = [0.5e-6 * k for k in range(31)]  # 0 .. 15 us
    pairs = [1 if (2 <= k <= 5 or 7 <= k <= 8 or 20 <= k <= 24) else 0 for k in range(31)]
    omega = [[0.0, 0.0, -100.0 * k] for k in range(31)]
    vel = [[1.0, -1.0 + 0.1 * k, 0.0] for k in range(31)]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "result.h5")
        write_series(path, t, pairs, vel, omega)
        two = describe(path, 2e-6)
        three = describe(path, 0.4e-6)
    ok = (len(two) == 2 and two[0]["start"] == t[2] and two[0]["end"] == t[8]
          and two[0]["impactors"][0]["angular_velocity"][2] == -900.0
          and two[1]["start"] == t[20] and two[1]["impactors"][0]["velocity"][1] == -1.0 + 0.1 * 25
          and len(three) == 3 and three[0]["end"] == t[5] and three[1]["start"] == t[7])
    if not ok:
        sys.exit(f"contact_episodes self-test failed: {two} {three}")
    print("contact_episodes self-test: passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+", help="result.h5 files")
    parser.add_argument("--min-flight", type=float, default=2e-6, help="s of free flight that end a contact")
    args = parser.parse_args()
    for path in args.results:
        found = describe(path, args.min_flight)
        print(f"{path}: {len(found)} contact episode(s)")
        for k, ep in enumerate(found):
            for body, state in ep["impactors"].items():
                v, w = state["velocity"], state["angular_velocity"]
                print(f"  {k + 1}: {ep['start'] * 1e6:7.2f} - {ep['end'] * 1e6:7.2f} us  impactor {body}: "
                      f"v ({v[0]:.3f}, {v[1]:.3f}, {v[2]:.3f}) m/s, omega ({w[0]:.0f}, {w[1]:.0f}, {w[2]:.0f}) rad/s")


if __name__ == "__main__":
    main()
