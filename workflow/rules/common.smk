# Settings and path helpers of every stage; the stage files hold only rules (snakemake --lint).
import json
import re
import sys

from pipeline.fall.scenarios import FIGURE_FILES, person_names, scenario_names
from pipeline.fe.cases import (
    case_labels,
    check_fe_scenarios,
    fe_case_scenarios,
    grid_scenarios,
    job_memory_mb,
    protocol_cases,
)
from pipeline.fe.protocols import PAPER_LITERAL, table3_name
from pipeline.codeversion import script_code_version
from pipeline.provenance import config_checksum
from pipeline.ct.dicom_io import dicom_folder_fingerprint
from pipeline.clean import stale_outputs
from pipeline.ct.volume_io import file_fingerprint
from pipeline.mesh.segmentation import with_dataset_overrides


def script_code(name):
    """Fingerprint of workflow/scripts/<name> and every pipeline module it imports (a rule param)."""
    return script_code_version(f"{workflow.basedir}/workflow/scripts/{name}")


# Script paths are written literally ("../scripts/x.py", relative to the .smk):
# a helper named `script` would shadow Snakemake's own and break every rule.


# ---- Fall stage (fall.smk) ----

try:
    FALL_SCENARIOS = scenario_names(config["fall"])
    # the top-level `subjects` list: one scenario set per person (rule fall_person)
    PERSONS = person_names(config["subjects"])
except ValueError as err:
    sys.exit(f"config/config.yaml: {err}")

# Each rule is keyed on the config values it reads, so e.g. changing the fracture
# threshold redraws the summary and figures without re-simulating.
FALL_SIMULATION_KEYS = sorted(set(config["fall"]) - {"fracture_threshold_per_hand_N"})
FALL_TABLE2_KEYS = ["formulation", "subject", "solver", "t_max_s", "table2"]


def fall_config_json(keys, **extra):
    return json.dumps(
        {**{key: config["fall"][key] for key in keys}, **extra}, sort_keys=True
    )


def grf_csv(scenario):
    """Path of the GRF history of a fall scenario (for the FE stage)."""
    if scenario not in FALL_SCENARIOS:
        raise ValueError(
            f"fall scenario {scenario!r} is not configured (known: {', '.join(FALL_SCENARIOS)})"
        )
    return f"results/fall/{scenario}/grf.csv"


# ---- CT ingest (ct.smk) ----

DATASETS = sorted(config["datasets"])
PHANTOM_DATASETS = [name for name in DATASETS if "phantom" in config["datasets"][name]]
# datasets given as a NIfTI/NRRD volume (rule ct_import_volume) and those read from DICOM (rule ct_ingest)
VOLUME_DATASETS = [name for name in DATASETS if "volume" in config["datasets"][name]]
DICOM_DATASETS = [name for name in DATASETS if name not in VOLUME_DATASETS]


def _dataset_pattern(names):
    return "|".join(re.escape(name) for name in names) or "(?!)"


def dicom_dir(wildcards):
    """DICOM folder of a dataset: the generated phantom series or the configured dicom_dir."""
    entry = config["datasets"][wildcards.dataset]
    if "phantom" in entry:
        return rules.ct_phantom.output.dicom.format(dataset=wildcards.dataset)
    return entry["dicom_dir"]


def generated_dicom(wildcards):
    """Input of ct_ingest: a phantom's generated series. A user dicom_dir is no input (its path may name the
    patient and Snakemake records inputs in .snakemake/); the script reads it from the config.
    """
    if wildcards.dataset in PHANTOM_DATASETS:
        return dicom_dir(wildcards)
    return []


def dicom_fingerprint(wildcards):
    """Param of ct_ingest for a user dataset: a hash of its files' names, sizes and times (re-runs ingest when
    a file changes; reveals no path)."""
    if wildcards.dataset in PHANTOM_DATASETS:
        return ""
    return dicom_folder_fingerprint(dicom_dir(wildcards))


def truth_labels(wildcards):
    """Ground-truth radius labels on the ingested grid (phantom datasets), else nothing."""
    if wildcards.dataset in PHANTOM_DATASETS:
        return rules.ct_phantom.output.truth.format(dataset=wildcards.dataset)
    return []


# ---- Segmentation, surface, mesh, materials (mesh.smk) ----


def segmentation_settings(dataset):
    """The segmentation block with the dataset's overrides (seed, threshold_hu, distal_end, roi_mm)."""
    return with_dataset_overrides(
        config["segmentation"], config["datasets"][dataset], dataset
    )


def segmentation_settings_json(dataset):
    """Param of mesh_segment: the settings, with a seed_file's (private) path replaced by a marker."""
    settings = segmentation_settings(dataset)
    if settings.get("seed_file"):
        settings["seed_file"] = "<seed_file>"
    return json.dumps(settings, sort_keys=True)


def user_file_fingerprint(dataset, key):
    """Param in place of a user file (volume, mask, seed_file) as input: its path may name the patient and
    Snakemake records inputs; the script reads the path from the config."""
    entry = config["datasets"][dataset]
    path = entry.get(key) or (
        config["segmentation"].get(key) if key == "seed_file" else None
    )
    return file_fingerprint(path)


# ---- FE (fe.smk) ----

try:
    check_fe_scenarios(config["fe"], config["fall"], FALL_SCENARIOS)
except ValueError as err:
    sys.exit(f"config/config.yaml: {err}")
FE_CASES = fe_case_scenarios(config["fe"])
FE_LOAD_PROTOCOLS = list(config["fe"]["load_protocols"])
# every v0 × φ_arm fall scenario, each loaded by its own GRF on every protocol's solved model
FE_RISK_MAP_SCENARIOS = grid_scenarios(config["fall"])


def fe_case_paths(name):
    """Output paths ``results/{dataset}/fe/<case>/<name>`` of fe_protocol, one for each case of ``{protocol}``."""
    return [
        f"results/{{dataset}}/fe/{{protocol}}_{label}/{name}"
        for label in case_labels(config["fe"])
    ]


def fe_case_outputs(key, dataset):
    """Output ``key`` of rule fe_protocol for every FE case of ``dataset``, in the order of FE_CASES."""
    return [
        path.format(dataset=dataset, protocol=protocol)
        for protocol in FE_LOAD_PROTOCOLS
        for path in getattr(rules.fe_protocol.output, key)
    ]


def fe_protocol_files(template):
    """One path per load protocol (config order): ``{name}`` → table3 / table3_<protocol>, ``{suffix}`` → "" / _<protocol>.

    The paper-literal protocol keeps the plain names (table3.csv, fig12_von_mises.png).
    """
    return [
        template.format(
            name=table3_name(protocol),
            suffix="" if protocol == PAPER_LITERAL else f"_{protocol}",
            dataset="{dataset}",
        )
        for protocol in FE_LOAD_PROTOCOLS
    ]


def fe_sensitivity_cases():
    """The radial-neck cases (one per φ_arm), whose GRFs load the band sensitivity table."""
    return protocol_cases(FE_CASES, PAPER_LITERAL)


def fe_sensitivity_csv():
    """The radial-neck band sensitivity table as an input of fe_table3, if that protocol is run."""
    if PAPER_LITERAL in FE_LOAD_PROTOCOLS:
        return rules.fe_sensitivity.output.csv
    return []


def fe_case_mem_mb():
    """Memory request of one FE model and its cases, from the measured peaks (pipeline.fe.cases.job_memory_mb)."""
    return job_memory_mb(config["mesh"]["target_elements"])


# ---- Outputs of an earlier config (clean.smk) ----


def current_outputs():
    """What the config asks for, by the names that become folders (pipeline.clean.stale_outputs)."""
    return {
        "fall_scenarios": FALL_SCENARIOS,
        "datasets": DATASETS,
        "phantom_datasets": PHANTOM_DATASETS,
        "fe_cases": list(FE_CASES),
        "fe_protocols": FE_LOAD_PROTOCOLS,
        "subjects": PERSONS,
    }


def current_outputs_json():
    return json.dumps(current_outputs(), sort_keys=True)


def warn_stale_outputs():
    """One line on stderr when results/ still holds scenarios, cases or datasets the config no longer has."""
    stale = stale_outputs(".", **current_outputs())
    if stale:
        print(
            f"note: {len(stale)} output folder(s)/file(s) of scenarios, FE cases or datasets that the config "
            f"no longer asks for (e.g. {stale[0].as_posix()}); `snakemake clean_stale` removes them",
            file=sys.stderr,
        )


warn_stale_outputs()


# ---- Viewer (viewer.smk) ----

# The committed, minified three.js bundle the page inlines (built from workflow/viewer/src by `npm run build`).
VIEWER_BUNDLE = f"{workflow.basedir}/workflow/viewer/dist/viewer.js"


# ---- Targets of `rule all` (called after every stage file is included) ----


def fall_targets():
    return [
        *rules.fall_simulate.output,
        *rules.fall_summary.output,
        *rules.fall_table2.output,
        *rules.fall_figures.output,
        *expand(rules.fall_person.output.summary, subject=PERSONS),
    ]


def ct_targets():
    return expand(rules.ct_ingest.output, dataset=DATASETS)


def mesh_targets():
    return [
        *expand(rules.mesh_segment.output.report, dataset=DATASETS),
        *expand(rules.mesh_segment_qc.output.figure, dataset=DATASETS),
        *expand(rules.mesh_volume.output.quality, dataset=DATASETS),
        *expand(rules.mesh_volume.output.axes, dataset=DATASETS),
        *expand(rules.mesh_materials.output, dataset=DATASETS),
    ]


def fe_targets():
    return [
        *expand(rules.fe_table3.output, dataset=DATASETS),
        *[path for dataset in DATASETS for path in fe_case_outputs("series", dataset)],
        *(
            expand(rules.fe_risk_map.output, dataset=DATASETS)
            if FE_RISK_MAP_SCENARIOS
            else []
        ),
        *(
            expand(rules.fe_sensitivity.output.csv, dataset=DATASETS)
            if PAPER_LITERAL in FE_LOAD_PROTOCOLS
            else []
        ),
    ]


def viewer_targets():
    return expand(rules.viewer.output.html, dataset=DATASETS)
