"""``hexa-check schema``: the JSON Schema of trajectory files, for editors and CI."""

from __future__ import annotations

import click

from hexa_check.exit_codes import ExitCode


@click.command(epilog="Example:\n\n  hexa-check schema -o trajectory.schema.json")
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to FILE instead of stdout.")
def schema(output: str | None) -> int:
    """Print the JSON Schema (draft 2020-12) of trajectory files."""
    from hexa_check.report.json_text import json_text
    from hexa_check.trajectory.schema import json_schema

    text = json_text(json_schema())
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
    else:
        click.echo(text, nl=False)
    return ExitCode.SAFE
