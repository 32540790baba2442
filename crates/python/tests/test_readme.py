"""The `>>>` examples of the repository's README.md, run as a doctest: their shown output is
what the package prints, so they cannot go stale (the README's `$ mrdamp` examples are run by
crates/cli/tests/readme.rs)."""

import doctest

from conftest import ROOT


def test_readme_python_examples_print_what_they_show():
    result = doctest.testfile(str(ROOT / "README.md"), module_relative=False, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0, "no >>> example found in README.md"
    assert result.failed == 0, f"{result.failed} of {result.attempted} README >>> examples failed (see above)"
