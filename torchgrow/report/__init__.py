"""The results page's parts that the package can test: tables built from run summaries (never typed in)."""
