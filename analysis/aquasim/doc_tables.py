"""Runs with warnings in the generated Markdown tables of the documents
(walking_report.py: docs/walking.md; reproduction.py: docs/reproduction.md):
a numbered mark in the row of a run that warns ("ok ⚠1") and, under the
table, a footnote per mark with the run and its warnings' texts, so that a
reader of the document sees which runs warn and why. A table whose runs have
no warnings is unchanged.

    notes = TableWarnings()
    cell = status + notes.mark("run 3 (slope = 15 deg)", warnings(f, 3))
    ...
    return table_text + notes.footnotes()
"""
from .style import WARNING_SIGN

FOOTNOTES = 12  # marks with their texts under a table; more are counted


class TableWarnings:
    """The warned runs of one generated table, numbered in row order."""

    def __init__(self, most=FOOTNOTES, source=""):
        self.notes = []  # (who, texts), mark k is notes[k - 1]
        self.most = most
        self.source = source  # the results file `aquasim info` would list the rest from

    def mark(self, who, texts):
        """' ⚠N' to append to the row's cell when `texts` (the run's
        warnings) are not empty, '' otherwise; the same run marked twice
        (a run in several rows or tables) keeps its number."""
        if not texts:
            return ""
        for k, (known, _) in enumerate(self.notes):
            if known == who:
                return f" {WARNING_SIGN}{k + 1}"
        self.notes.append((who, list(texts)))
        return f" {WARNING_SIGN}{len(self.notes)}"

    def __bool__(self):
        return bool(self.notes)

    def footnotes(self, heading=""):
        """The table's footnotes (a blank line, `heading` and a blank line if
        given, then one list item per mark, '- ⚠1 run 3 (slope = 15 deg)
        warns: chatter: ...; support lost: ...'), '' without marks."""
        if not self.notes:
            return ""
        lines = [f"- {WARNING_SIGN}{k + 1} {who} warns: {'; '.join(texts)}"
                 for k, (who, texts) in enumerate(self.notes[:self.most])]
        if len(self.notes) > self.most:
            where = f"`aquasim info {self.source}`" if self.source else "`aquasim info`"
            lines.append(f"- and {len(self.notes) - self.most} more runs with warnings "
                         f"({where} lists them)")
        return "\n" + (f"{heading}\n\n" if heading else "") + "\n".join(lines) + "\n"
