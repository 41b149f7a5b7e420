"""Packaging glue: the toolkit's committed findings and the paper's reproduced sweep travel
inside the wheel (``verify/bundled/``), so an installed tool reports what the checkout
reports. The files stay where the repository keeps them; they are copied at build time.

The compiled Q(sqrt3) kernel (``algorithms/_qsqrt3.c``) is built by every install, editable
or not, with the machine's C compiler and Python headers. It is optional: where it cannot
be built, the build prints one warning line and the tool runs on the pure-Python kernel,
which computes the same numbers (``algorithms.field.KERNEL`` says which one runs, and
``verify --version`` why). pip shows a build's output only with ``-v`` (or when the build
fails, which an optional extension never makes it), so under ``pip install -q``, or even
without ``-q``, that line is not seen: ``verify --version`` is where a user learns it."""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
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


class BuildOptionalKernel(build_ext):
    """The compiled kernel, or one line saying why not: setuptools' own message for a failed
    optional extension is a few lines among the compiler's."""

    def build_extension(self, ext: Extension) -> None:
        try:
            super().build_extension(ext)
        except Exception as e:  # noqa: BLE001 - any failure: the pure-Python kernel runs instead
            if not getattr(ext, "optional", False):
                raise
            reason = " ".join(str(e).split()) or type(e).__name__
            sys.stderr.write(
                f"warning: the compiled kernel {ext.name} was not built ({reason}); the pure-Python kernel "
                "runs instead, with the same results, about 3x slower (verify --version says which runs)\n"
            )


KERNEL = Extension(
    "algorithms._qsqrt3",
    sources=["algorithms/_qsqrt3.c"],
    extra_compile_args=["-O2", "-std=c11"],
    optional=True,
)

setup(cmdclass={"build_py": BuildWithFindings, "build_ext": BuildOptionalKernel}, ext_modules=[KERNEL])
