# pre-commit hook definitions of hexa-check (https://pre-commit.com): a project that keeps its
# robot programmes in git adds to its .pre-commit-config.yaml
#
#   repos:
#     - repo: <the hexa-check repository>
#       rev: v0.1.0
#       hooks:
#         - id: hexa-check-validate
#
# and every commit that changes a programme under trajectories/ or programmes/ is validated:
# exit 1 (a finding) or 2 (a bad file) stops the commit. See docs/ci.md.
- id: hexa-check-validate
  name: hexa-check validate
  description: Validate changed robot programmes (singularity index, braking distance, joint limits).
  entry: hexa-check validate
  language: python
  files: '(^|/)(trajectories|programmes)/.*\.(ya?ml)$'
  exclude: '\.proposed(-\d+)?\.ya?ml$'
  types: [file]
  pass_filenames: true
  require_serial: true
  minimum_pre_commit_version: "2.9.0"
