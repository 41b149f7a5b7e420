"""Packaging glue: the toolkit's committed findings and the paper's reproduced sweep travel
inside the wheel (``verify/bundled/``), so an installed tool reports what the checkout
reports. The files stay where the repository keeps them; they are copied at build time.

The compiled Q(sqrt3) kernel (``algorithms/_qsqrt3.c``) is built by every install, editable
or not, with the machine's C compiler and Python headers. It is optional: where it cannot
be built, pip says so and the tool runs on the pure-Python kernel, which computes the
same numbers (``algorithms.field.KERNEL`` says which one runs)."""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
#: (source, destination inside the package): what an installed tool starts from.
BUNDLED = (
    ("counterexamples", "verify/bundled/counterexamples"),
    ("reproduction/averages.csv", "verify/bundled/reproduction/averages.csv"),
)


class BuildWithFindings(build_py):
    def run(self) -> None:
        super().run()
        for source, target in BUNDLED:
            src, dst = HERE / source, Path(self.build_lib) / target
            if src.is_dir():
                shutil.rmtree(dst, ignore_errors=True)  # a finding removed from the repository goes too
                dst.mkdir(parents=True, exist_ok=True)
                for f in sorted(src.glob("*.json")):
                    if not f.name.startswith("."):
                        shutil.copy2(f, dst / f.name)
            elif src.is_file():
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dst)


KERNEL = Extension(
    "algorithms._qsqrt3",
    sources=["algorithms/_qsqrt3.c"],
    extra_compile_args=["-O2", "-std=c11"],
    optional=True,
)

setup(cmdclass={"build_py": BuildWithFindings}, ext_modules=[KERNEL])
