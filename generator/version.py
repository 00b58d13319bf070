"""The version of strapcal, recorded in every results file and generated source."""

__version__ = "0.1.0"
