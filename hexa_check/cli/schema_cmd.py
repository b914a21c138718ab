"""``hexa-check schema``: the JSON Schema of trajectory files, for editors and CI."""

from __future__ import annotations

import click

from hexa_check.exit_codes import ExitCode


@click.command(
    epilog="""\b
Examples:
  hexa-check schema -o trajectory.schema.json
  hexa-check schema --report -o report.schema.json   # of validate --format json"""
)
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to FILE instead of stdout.")
@click.option("--report", is_flag=True, help="The schema of the JSON report (--format json) instead.")
def schema(output: str | None, report: bool) -> int:
    """Print the JSON Schema (draft 2020-12) of trajectory files, or of the JSON report."""
    from hexa_check.report.json_text import json_text

    if report:
        from hexa_check.report.report_schema import report_schema as json_schema
    else:
        from hexa_check.trajectory.schema import json_schema

    text = json_text(json_schema())
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
    else:
        click.echo(text, nl=False)
    return ExitCode.SAFE
