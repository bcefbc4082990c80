"""What a study contributes to its report: comparison rows, tables and figures."""
from dataclasses import dataclass, field


@dataclass
class ReportTable:
    slug: str          # file name stem under tables/
    title: str
    header: list
    rows: list         # lists of cells, already formatted (str) or numbers
    note: str = ""     # how the values were obtained


@dataclass
class Figure:
    file: str          # name under figures/
    caption: str


@dataclass
class StudyReport:
    study: str
    title: str
    paper: str
    rows: list = field(default_factory=list)      # verdicts.Row, the paper-vs-flightsim table
    tables: list = field(default_factory=list)    # ReportTable, after the case table
    figures: list = field(default_factory=list)   # Figure
    notes: list = field(default_factory=list)     # short paragraphs shown before the figures
