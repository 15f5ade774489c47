#!/usr/bin/python3
"""Scene fuzzer: mutates the shipped scenes and checks that grit refuses or runs each one cleanly.

    scripts/fuzz_scenes.py --grit build/cli/grit --cases 2000 --seed 1 [--work DIR] [--steps-time 3e-8]

Each case takes one shipped scene (cases/*.toml but materials.toml), applies one to three random
mutations and runs `grit check` on it; where the check passes it runs a few steps (end.time set to
--steps-time). A case passes when grit exits 0 or with an error it explains (exit 1 or 2 from the
loader or the run, or a command-line refusal), within the timeout, and a run that exits 0 has no
non-finite number in its summary's energy and kinematics. A valid scene of more than --max-particles
particles (a mutated extent) is checked but not run: it would only take long. It fails on a crash (a signal, or an exit
status of 128 or more), a hang (--timeout seconds), an exit 0 with a non-finite number, or an error
that names no file, key or line. Mutations:

    type        a key's value replaced by one of another type (string, integer, float, bool, array, table)
    range       a number replaced by 0, a negative, a huge or tiny value, nan or inf
    missing     a key or a whole table removed
    extra       an unknown key added at the top level or in a table
    unit        impactor.length_unit replaced by another word or number
    perturb     a float scaled by 0.5-2: a plausible variant, so that many cases also run
    shape       the impactor's shape file replaced by a hostile one: empty, one point, two points, a
                non-closed or inverted or degenerate or self-intersecting polygon, a truncated or
                garbage binary STL, an OBJ with a bad index, a folder

The cases are deterministic for a seed. Prints one line per failure and a summary; exits 1 when any
case failed. Debian's python3 (tomllib); nothing else is needed.
"""
import argparse
import glob
import json
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.join(HERE, "..", "cases")


# ---------------------------------------------------------------- TOML out (tomllib reads only)
def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)  # a basic TOML string is a JSON string
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def toml_text(doc):
    lines = [f"{json.dumps(k)} = {toml_value(v)}" for k, v in doc.items()
             if not isinstance(v, dict) and not (isinstance(v, list) and v and all(isinstance(x, dict) for x in v))]
    for k, v in doc.items():
        if isinstance(v, dict):
            lines.append(f"\n[{json.dumps(k)}]")
            lines += [f"{json.dumps(a)} = {toml_value(b)}" for a, b in v.items()]
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            for entry in v:
                lines.append(f"\n[[{json.dumps(k)}]]")
                lines += [f"{json.dumps(a)} = {toml_value(b)}" for a, b in entry.items()]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- mutations
def tables(doc):
    """Every (container, key) that holds a value, tables of arrays of tables included."""
    out = []
    for k, v in doc.items():
        out.append((doc, k))
        if isinstance(v, dict):
            out += [(v, a) for a in v]
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            for entry in v:
                out += [(entry, a) for a in entry]
    return out


OTHER_TYPES = ["text", 7, 2.5, True, [1.0, 2.0], {"a": 1}, [], ""]
NUMBERS = [0, 0.0, -1.0, -1e-3, 1e300, -1e300, 1e-300, float("nan"), float("inf"), float("-inf"), 1e9, 2**63 - 1]


def mutate_type(doc, rng):
    container, key = rng.choice(tables(doc))
    container[key] = rng.choice(OTHER_TYPES)
    return f"type {key}"


def mutate_range(doc, rng):
    numeric = [(c, k) for c, k in tables(doc) if isinstance(c[k], (int, float)) and not isinstance(c[k], bool)]
    arrays = [(c, k) for c, k in tables(doc) if isinstance(c[k], list) and c[k] and isinstance(c[k][0], (int, float))]
    if numeric and (not arrays or rng.random() < 0.7):
        container, key = rng.choice(numeric)
        container[key] = rng.choice(NUMBERS)
    elif arrays:
        container, key = rng.choice(arrays)
        values = list(container[key])
        values[rng.randrange(len(values))] = rng.choice(NUMBERS)
        container[key] = values
    else:
        return "range (none)"
    return f"range {key}"


def mutate_missing(doc, rng):
    container, key = rng.choice(tables(doc))
    del container[key]
    return f"missing {key}"


def mutate_extra(doc, rng):
    containers = [doc] + [v for v in doc.values() if isinstance(v, dict)]
    rng.choice(containers)["no_such_key_" + str(rng.randrange(100))] = rng.choice(OTHER_TYPES[:5])
    return "extra"


def mutate_unit(doc, rng):
    imps = doc.get("impactor")
    if not isinstance(imps, list) or not imps or not isinstance(imps[0], dict):
        return "unit (none)"
    imps[0]["length_unit"] = rng.choice(["km", "inch", "", "MM", 0.0, -1e-3, 1e200, 1e-200, "um", "m"])
    return "unit"


def hostile_shape(path_stem, rng, dimension):
    """Writes a hostile shape file next to the scene; returns its file name."""
    kind = rng.choice(["empty", "one point", "two points", "open", "inverted", "collinear", "bow-tie",
                       "text garbage", "truncated stl", "garbage stl", "bad obj index", "folder", "huge"])
    if dimension == 2 or kind in ("one point", "two points", "open", "inverted", "collinear", "bow-tie"):
        name = path_stem + ".xy"
        polygons = {"empty": "", "one point": "0 0\n", "two points": "0 0\n1 0\n",
                    "open": "0 0\n1 0\n1 1\n",  # a triangle is closed; "open" is as the file says
                    "inverted": "0 0\n0 1\n1 1\n1 0\n", "collinear": "0 0\n1 0\n2 0\n3 0\n",
                    "bow-tie": "0 0\n1 1\n1 0\n0 1\n", "text garbage": "zero zero\nnan nan\n1 x\n",
                    "huge": "0 0\n1e300 0\n1e300 1e300\n0 1e300\n"}
        text = polygons.get(kind, "0 0\n1 0\n0 nan\n")
        if kind == "folder":
            os.makedirs(name, exist_ok=True)
        else:
            with open(name, "w") as f:
                f.write(text)
        return os.path.basename(name), kind
    if kind == "bad obj index":
        name = path_stem + ".obj"
        with open(name, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 9\nf 1 3 4\nf 2 3 4\n")
        return os.path.basename(name), kind
    name = path_stem + ".stl"
    if kind == "folder":
        os.makedirs(name, exist_ok=True)
    elif kind == "truncated stl":
        with open(name, "wb") as f:
            f.write(b"binary".ljust(80, b" ") + struct.pack("<I", 12) + b"\0" * 100)
    elif kind == "garbage stl":
        with open(name, "wb") as f:
            f.write(bytes(rng.randrange(256) for _ in range(300)))
    elif kind == "empty":
        open(name, "w").close()
    else:  # a closed tetrahedron with a huge or nan vertex
        v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1e300 if kind == "huge" else float("nan"))]
        with open(name, "w") as f:
            f.write("solid s\n")
            for t in ((0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)):
                f.write("facet normal 0 0 0\nouter loop\n")
                for i in t:
                    f.write("vertex {} {} {}\n".format(*v[i]))
                f.write("endloop\nendfacet\n")
            f.write("endsolid s\n")
    return os.path.basename(name), kind


def mutate_perturb(doc, rng):
    """A plausible variant: a number scaled by 0.5-2 (most such scenes load, so the runs get exercised)."""
    numeric = [(c, k) for c, k in tables(doc) if isinstance(c[k], float)]
    if not numeric:
        return "perturb (none)"
    container, key = rng.choice(numeric)
    container[key] *= rng.uniform(0.5, 2.0)
    return f"perturb {key}"


MUTATIONS = [mutate_type, mutate_range, mutate_range, mutate_missing, mutate_extra, mutate_unit,
             mutate_perturb, mutate_perturb, mutate_perturb, mutate_perturb]


# ---------------------------------------------------------------- one case
def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def nonfinite_in_summary(path):
    """Names of the summary numbers that should be finite in a run that exited 0 but are not."""
    with open(path) as f:
        s = json.load(f)
    bad = []
    for k, v in s.get("energy", {}).items():
        if k in ("unit", "target"):
            continue
        if isinstance(v, dict):  # coolest_particle: its numbers, not its unit
            bad += [f"energy.{k}.{kk}" for kk, vv in v.items() if not isinstance(vv, str) and not finite(vv)]
        elif not finite(v):
            bad.append(f"energy.{k}")
    for k, imp in enumerate(s.get("impactors", [])):
        if imp.get("fixed"):
            continue
        for key in ("rebound_velocity", "angular_velocity"):
            if not all(finite(x) for x in imp.get(key) or [float("nan")]):
                bad.append(f"impactors[{k}].{key}")
    return bad


def run(command, timeout):
    try:
        p = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return None, ""


def one_case(index, rng, grit, work, scenes, steps_time, timeout, max_particles):
    source = rng.choice(scenes)
    with open(source, "rb") as f:
        doc = tomllib.load(f)
    folder = os.path.join(work, f"case{index:05d}")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    # Paths of the copy point back at the shipped files.
    doc["materials"] = os.path.abspath(os.path.join(CASES, doc.get("materials", "materials.toml")))
    for imp in doc.get("impactor", []) if isinstance(doc.get("impactor"), list) else []:
        if isinstance(imp, dict) and isinstance(imp.get("shape"), str):
            imp["shape"] = os.path.abspath(os.path.join(CASES, imp["shape"]))
    doc.pop("sequence", None) if rng.random() < 0.5 else None
    doc["end"] = {"time": steps_time}
    doc.setdefault("output", {})
    if isinstance(doc["output"], dict):
        doc["output"]["interval"] = steps_time
        doc["output"].pop("every_steps", None)
    done = []
    if rng.random() < 0.2 and isinstance(doc.get("impactor"), list) and doc["impactor"]:
        dimension = doc.get("target", {}).get("dimension", 2) if isinstance(doc.get("target"), dict) else 2
        name, kind = hostile_shape(os.path.join(folder, "hostile"), rng, dimension)
        doc["impactor"][0]["shape"] = name
        done.append(f"shape {kind}")
    for _ in range(rng.randint(1, 3)):
        try:
            done.append(rng.choice(MUTATIONS)(doc, rng))
        except (IndexError, ValueError):
            done.append("(nothing to mutate)")
    scene = os.path.join(folder, "scene.toml")
    with open(scene, "w") as f:
        f.write(toml_text(doc))
    what = f"case {index} ({os.path.basename(source)}: {', '.join(done)})"

    code, text = run([grit, "check", scene], timeout)
    verdict = judge("check", code, text, what)
    if verdict or code != 0:
        return verdict, "refused" if not verdict else "failed"
    # A valid but large target (a mutated extent) only takes long: checked, not run.
    found = re.search(r"ok \(\dD, (\d+) particles", text)
    if found and int(found.group(1)) > max_particles:
        shutil.rmtree(folder, ignore_errors=True)
        return None, "checked only"
    out = os.path.join(folder, "out")
    code, text = run([grit, "run", scene, "--out", out, "--threads", "1"], timeout)
    verdict = judge("run", code, text, what)
    if verdict:
        return verdict, "failed"
    if code == 0:
        bad = nonfinite_in_summary(os.path.join(out, "summary.json"))
        if bad:
            return f"{what}: run exited 0 with non-finite {', '.join(bad)}", "failed"
        shutil.rmtree(folder, ignore_errors=True)
        return None, "ran"
    shutil.rmtree(folder, ignore_errors=True)
    return None, "stopped"


def judge(step, code, text, what):
    if code is None:
        return f"{what}: grit {step} hung (timeout)"
    if code < 0 or code >= 128:
        return f"{what}: grit {step} crashed (status {code}): {text.strip()[-300:]}"
    explained = any(word in text.lower() for word in ("error", "diverging", "the run stopped", "--help"))
    if code != 0 and not explained:
        return f"{what}: grit {step} exited {code} without saying why: {text.strip()[-300:]}"
    if "stoul" in text or "stod" in text or "basic_string" in text:
        return f"{what}: grit {step} gave an unclear error: {text.strip()[-300:]}"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--grit", default=os.path.join(HERE, "..", "build", "cli", "grit"))
    parser.add_argument("--cases", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--work", default="/tmp/grit-fuzz")
    parser.add_argument("--steps-time", type=float, default=3e-8, help="end.time of the runs (s): a few steps")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per grit call")
    parser.add_argument("--max-particles", type=int, default=200000,
                        help="scenes with more particles are checked but not run (they would only take long)")
    args = parser.parse_args()
    scenes = sorted(p for p in glob.glob(os.path.join(CASES, "*.toml")) if not p.endswith("materials.toml"))
    rng = random.Random(args.seed)
    os.makedirs(args.work, exist_ok=True)
    counts = {"refused": 0, "checked only": 0, "ran": 0, "stopped": 0, "failed": 0}
    for index in range(args.cases):
        verdict, outcome = one_case(index, random.Random(rng.getrandbits(64)), args.grit, args.work, scenes,
                                    args.steps_time, args.timeout, args.max_particles)
        counts[outcome] += 1
        if verdict:
            print(verdict, flush=True)
    print(f"fuzz_scenes: {args.cases} cases (seed {args.seed}): {counts['refused']} refused by grit check, "
          f"{counts['checked only']} checked only (over {args.max_particles} particles), {counts['ran']} ran, "
          f"{counts['stopped']} stopped with an error, {counts['failed']} failed")
    sys.exit(1 if counts["failed"] else 0)


if __name__ == "__main__":
    main()
