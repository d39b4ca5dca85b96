#!/usr/bin/env python3
"""`overmps schema` against the scenes: every shipped scene and the bad-input base are valid,
and faults the schema can see (an unknown or misspelt key, a wrong type, a value out of range,
a mode that is not one of its words, a missing required key) are not.
Usage: scene_schema_test.py OVERMPS_BIN SOURCE_DIR. Exit 77 (skipped) without python3-jsonschema."""
import copy, glob, json, os, subprocess, sys

try:
    import jsonschema, yaml
except ImportError as e:
    print(f"skip: {e} (Debian: python3-jsonschema, python3-yaml)")
    sys.exit(77)

binary, src = sys.argv[1], sys.argv[2]
schema = json.loads(subprocess.run([binary, "schema"], check=True, capture_output=True, text=True).stdout)
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
failed = 0

def check(label, doc, valid):
    global failed
    errors = list(validator.iter_errors(doc))
    if bool(errors) == valid:
        failed += 1
        why = f": {errors[0].message}" if errors else ""
        print(f"FAIL {label}: expected {'valid' if valid else 'invalid'}{why}")
    else:
        print(f"ok   {label}" + (f" ({errors[0].message})" if errors else ""))

scenes = sorted(glob.glob(os.path.join(src, "mps/cases/*.yaml")))
assert scenes, "no scenes in mps/cases"
for f in scenes + [os.path.join(src, "tests/stress/bad-input-base.yaml")]:
    check(os.path.relpath(f, src), yaml.safe_load(open(f)), True)

base = yaml.safe_load(open(os.path.join(src, "mps/cases/kleefsman-opt.yaml")))
def fault(label, edit):
    doc = copy.deepcopy(base)
    edit(doc)
    check(label, doc, False)

fault("misspelt top key", lambda d: d.update(resolutoin=d.pop("resolution")))
fault("unknown numerics key", lambda d: d.setdefault("numerics", {}).update(gama=0.01))
fault("spacing a word", lambda d: d["resolution"].update(spacing="fine"))
fault("negative density", lambda d: d["physics"].update(density=-1))
fault("courant above 1", lambda d: d["time"].update(courant=2))
fault("chi0 = 1", lambda d: d["overlap"].update(chi0=1))
fault("kernel radius 9", lambda d: d.setdefault("numerics", {}).update(re_laplacian=9))
fault("ppe_coarse_cell 0.5", lambda d: d.setdefault("numerics", {}).update(ppe_coarse_cell=0.5))
fault("integer a fraction", lambda d: d.setdefault("numerics", {}).update(wall_layers=2.5))
fault("gradient not a mode", lambda d: d.setdefault("numerics", {}).update(gradient="sideways"))
fault("no time.end", lambda d: d["time"].pop("end"))
fault("overlap without region", lambda d: d["overlap"].pop("region"))
fault("probe named time", lambda d: d["probes"]["pressure"].update(time=[0.8, 0.4, 0.02]))
fault("probe of two numbers", lambda d: d["probes"]["pressure"].update(P1=[0.8, 0.4]))
fault("empty fluid", lambda d: d.update(fluid=[]))
fault("box without max", lambda d: d["fluid"][0].pop("max"))
around = copy.deepcopy(base)
around["overlap"].pop("region")
around["overlap"]["around"] = ["P1", "H2"]
check("overlap around probes instead of a region", around, True)
print(f"{failed} failed")
sys.exit(1 if failed else 0)
