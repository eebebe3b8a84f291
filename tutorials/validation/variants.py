"""The settings the study weighs, as changes to a tutorial's dictionaries, and where each
run of a tutorial at a resolution and setting lives, so the study and the validation
scripts share runs instead of repeating them.

Description
    Every tutorial has the same system/mpsSchemes, system/mpsSolution and
    constant/mpsModels layout, so one variant applies to any of them. A model is taken off
    the `models (...)` list by name, leaving the tutorial's other models (frameAcceleration
    in sloshing) in place.

Usage
    changes = variants.changes("noShifting", l0=0.01, end_time=0.6)
    folder = variants.run_folder("damBreak", 0.01, "noShifting")
"""

import os
import re

import caseRunner
import readers


def without_model(model):
    """A change of constant/mpsModels that removes `model` from the models list."""
    def change(text):
        pattern = re.compile(r"^(\s*models\s*\()([^)]*)\)", re.MULTILINE)
        match = pattern.search(text)
        if not match or model not in match.group(2).split():
            raise KeyError("constant/mpsModels: no model '%s' in the models list to remove" % model)
        kept = " ".join(word for word in match.group(2).split() if word != model)
        return text[:match.start()] + match.group(1) + kept + ")" + text[match.end():]
    change.__name__ = "without_" + model
    return change


def appended(text):
    """A change that appends `text` to a dictionary file (later entries override earlier
    ones and sub-dictionaries merge, so this also adds keys to an existing one)."""
    def change(original):
        return original.rstrip("\n") + "\n\n" + text
    change.__name__ = "appended " + text  # the run fingerprint tells the texts apart
    return change


# The paper's schemes exactly as written (etc/caseDicts/paper), included last so that they
# win over the tutorial's own entries. Its Neumann walls make the matrix non-symmetric: the
# solver's default is then BiCGSTAB.
PAPER = {
    "system/mpsSchemes": appended('#includeEtc "caseDicts/paper/mpsSchemes"\n'),
    "constant/mpsModels": appended('#includeEtc "caseDicts/paper/mpsModels"\n'),
    "system/controlDict": appended('#includeEtc "caseDicts/paper/controlDict"\n'),
}


def _pressure(key, value):
    """Adds `key value;` to the pressure dictionary of system/mpsSolution (before maxIter)."""
    def change(text):
        changed, count = re.subn(r"^(\s*)maxIter", r"\g<1>%s %s;\n\g<1>maxIter" % (key, value), text,
                                 count=1, flags=re.M)
        if count == 0:
            raise KeyError("system/mpsSolution: no 'maxIter' line in the pressure dictionary to add %s before" % key)
        return changed
    change.__name__ = "pressure %s %s" % (key, value)
    return {"system/mpsSolution": change}


def _schemes(key, value):
    # Appended, not replaced in place: a tutorial may take the key from an #includeEtc.
    return {"system/mpsSchemes": appended("%s %s;\n" % (key, value))}


# name -> (what it changes, the changes)
VARIANTS = {
    "default": ("the default method, as the tutorial runs it", {}),
    "coveredCircleSurface": ("freeSurface coveredCircle instead of numberDensity",
                             _schemes("freeSurface", "coveredCircle")),
    "noNeighbourCount": ("freeSurfaceCoeffs { neighbours 0; }: the plain number-density test, no neighbour count",
                         {"system/mpsSchemes": appended("freeSurfaceCoeffs { neighbours 0; }\n")}),
    "compressibilityOnP": ("pressureEquation { compressibilityMeanTime 0; }: the compressibility term on p "
                           "itself, not on p minus its mean",
                           {"system/mpsSchemes": appended("pressureEquation { compressibilityMeanTime 0; }\n")}),
    "waterCompressibility": ("pressureEquation { compressibility 0.45e-9; compressibilityMeanTime 0; }: "
                             "water's compressibility on p (the default until 22 December 2026)",
                             {"system/mpsSchemes": appended(
                                 "pressureEquation { compressibility 0.45e-9; compressibilityMeanTime 0; }\n")}),
    "neumannLayersWalls": ("wallBoundary neumannLayers instead of dummyParticles (so BiCGSTAB)",
                           _schemes("wallBoundary", "neumannLayers")),
    "noECS": ("densityErrorCompensation no", _schemes("densityErrorCompensation", "no")),
    "noShifting": ("shifting model off", {"constant/mpsModels": without_model("shifting")}),
    "noCollision": ("collision model off", {"constant/mpsModels": without_model("collision")}),
    "diagonalPreconditioner": ("preconditioner diagonal instead of twoLevel",
                               _pressure("preconditioner", "diagonal")),
    "tolerance1e-4": ("pressure tolerance 1e-4 instead of 1e-6",
                      {"system/mpsSolution": {"tolerance": "1e-4"}}),
    "tolerance1e-8": ("pressure tolerance 1e-8 instead of 1e-6",
                      {"system/mpsSolution": {"tolerance": "1e-8"}}),
    "paper": ("etc/caseDicts/paper: the paper's schemes as written (4 l0 Laplacian, Neumann walls, "
              "covered circle, full density source, negative pressures kept)", PAPER),
    "cellLinked": ("neighbourSearch cellLinked instead of smallCellVerlet",
                   _schemes("neighbourSearch", "cellLinked")),
}


def changes(variant, l0=None, end_time=None):
    """The dictionary changes of `variant`, plus the resolution and end time if given."""
    if variant not in VARIANTS:
        raise KeyError("unknown variant '%s'; valid variants: %s" % (variant, " ".join(VARIANTS)))
    result = {name: (dict(change) if isinstance(change, dict) else change)
              for name, change in VARIANTS[variant][1].items()}
    if l0 is not None:
        result.setdefault("system/generateDict", {})["l0"] = "%g" % l0
    if end_time is not None:
        result.setdefault("system/controlDict", {})["endTime"] = "%g" % end_time
    return result


def run_folder(tutorial_name, l0, variant, end_time=None):
    """The scratch folder of one run: <scratch>/<tutorial>-l0<l0>[-end<t>]-<variant>."""
    end = "" if end_time is None else "-end%g" % end_time
    return os.path.join(caseRunner.scratch_dir(), "%s-l0%g%s-%s" % (tutorial_name, l0, end, variant))


def tutorial_dir(name):
    return os.path.join(caseRunner.PROJECT_DIR, "tutorials", name)


def tutorial_l0(name):
    """The spacing the tutorial itself is generated with (its system/generateDict)."""
    return readers.read_l0(os.path.join(tutorial_dir(name), "system", "generateDict"))


def run(tutorial_name, l0=None, variant="default", end_time=None, reuse=True, extra_changes=None,
        label=None, processes=None):
    """Runs (or reuses) one tutorial at one resolution (default: the tutorial's) and setting;
    `extra_changes` are applied on top, `label` then names the run instead of `variant`;
    with `processes` mpsSolve runs in parallel on that many. Returns the run's folder."""
    l0 = tutorial_l0(tutorial_name) if l0 is None else l0
    change_set = changes(variant, l0, end_time)
    for name, change in (extra_changes or {}).items():
        change_set[name] = [change_set[name], change] if name in change_set else change
    name = (label or variant) + ("-np%d" % processes if processes else "")
    folder = run_folder(tutorial_name, l0, name, end_time)
    print("%s l0 = %g, %s: %s" % (tutorial_name, l0, name, folder), flush=True)
    return caseRunner.run_case(tutorial_dir(tutorial_name), folder, change_set, reuse=reuse,
                               processes=processes)
