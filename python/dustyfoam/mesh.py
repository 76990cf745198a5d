"""Placeholder replaced by the cylinder mesh generator."""


def main() -> None:
    raise SystemExit("dustyfoam-mesh: not built yet")
