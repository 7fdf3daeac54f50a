#!/usr/bin/env python3
"""Checks of the guard ledger's own logic (no GPU): the ablations it finds and the test files it
writes for them. Prints a closing "N passed, N failed" line; exit 1 on a failure."""
import pathlib
import sys
import tomllib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ledger  # noqa: E402

tally = ledger.Tally(sys.stdout)
check = tally.check

abl = ledger.ablations()
names = [a for a, _, _ in abl]
check("ablate_phong__accurate_lobe" in names, "the Phong lobe ablation is found")
check("ablate_cook_torrance" not in names and "ablate_plain_geometry" not in names, "helpers are not ablations")
check(all(s.startswith("sk_") and g for _, s, g in abl), "every ablation names a sibling and a guard")
check(("ablate_ward_anisotropic__scaled_exp", "sk_ward_anisotropic", "scaled_exp") in abl, "sibling and guard split at __")

tests = ledger.sibling_tests()
for a, s, _ in abl:
    check(s in tests, f"{a}: its sibling {s} has function tests")

# A rewritten file: only the sibling's tests, each on the ablation with the sibling's reference.
ward = ledger.FUNCTIONS / "ward.toml"
text = ledger.rewrite(ward, "sk_ward_anisotropic", "ablate_ward_anisotropic__scaled_exp")
doc = tomllib.loads(text)
check(doc["module"] == ledger.MODULE, "the module is the ablations'")
own = [t for t in tomllib.loads(ward.read_text())["test"] if t["function"] == "sk_ward_anisotropic"]
check(len(doc["test"]) == len(own) > 0, f"every test of the sibling is kept, no other ({len(doc['test'])} of {len(own)})")
check(all(t["function"] == "ablate_ward_anisotropic__scaled_exp" for t in doc["test"]), "each runs the ablation")
check(all(t["oracle"] == "glsl:sk_ward_anisotropic" for t in doc["test"]), "each against the sibling's reference")
check([t["inputs"] for t in doc["test"]] == [t["inputs"] for t in own], "inputs unchanged")

# As they stand: the sibling's tests alone, module and oracle untouched.
same = tomllib.loads(ledger.rewrite(ward, "sk_ward"))
check(same["module"] == "shadekit/ward.glsl", "the sibling's own module is kept")
check(all(t["function"] == "sk_ward" and "oracle" not in t for t in same["test"]), "the sibling's tests as they are")
check(ledger.rewrite(ward, "sk_phong", "ablate_phong__accurate_lobe") == "", "a file without the sibling gives nothing")

sys.exit(tally.summary())
