"""The archive schema versions, oldest first."""
