"""Example robograms for `verify check ... --algorithm` (see docs/your-algorithm.md)."""
