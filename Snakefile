# Broomstick forward fall -> GRF -> CT -> FE of the radius (Biesiacki et al. 2018).
# Thin on purpose: configuration, validation, includes and the final targets.
import sys

from snakemake.utils import min_version

from pipeline.config import ConfigError, validate_config

min_version("8.20")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


try:
    config.update(validate_config(config))
except ConfigError as err:
    # the config file(s) given with --configfile, by name (not a list of PosixPath), else the default
    sources = ", ".join(str(path) for path in workflow.overwrite_configfiles)
    sys.exit(f"{sources or 'config/config.yaml'}: {err}")


include: "workflow/rules/common.smk"
include: "workflow/rules/fall.smk"
include: "workflow/rules/ct.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/fe.smk"
include: "workflow/rules/sensitivity.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/viewer.smk"
include: "workflow/rules/clean.smk"


rule all:
    default_target: True
    input:
        fall_targets(),
        ct_targets(),
        mesh_targets(),
        fe_targets(),
        viewer_targets(),
        rules.provenance.output,
