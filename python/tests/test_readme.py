"""The README's "Use from Python" code runs as written, and its "Use from C++" code is the
code examples/cpp/main.cpp runs (CTest examples.cpp_consumer builds and runs that)."""
import os
import re
import textwrap


def section(readme: str, title: str) -> str:
    start = readme.index("## " + title)
    end = readme.find("\n## ", start + 1)
    return readme[start:end if end >= 0 else len(readme)]


def blocks(text: str, lang: str):
    return re.findall(r"```" + lang + r"\n(.*?)```", text, re.S)


def test_python_section_runs(source_dir, tmp_path, monkeypatch):
    py = blocks(section((source_dir / "README.md").read_text(), "Use from Python"), "python")
    assert py, "no python block in the README's Use from Python"
    monkeypatch.chdir(tmp_path)
    for code in py:
        exec(compile(code, "README.md", "exec"), {})
    assert os.path.exists(tmp_path / "ellipsoid.vtu")


def test_cpp_section_is_the_examples_code(source_dir):
    cpp = blocks(section((source_dir / "README.md").read_text(), "Use from C++"), "cpp")
    assert len(cpp) == 1
    main = (source_dir / "examples" / "cpp" / "main.cpp").read_text()
    excerpt = re.search(r"// README:begin[^\n]*\n(.*?)\n\s*// README:end", main, re.S).group(1)
    assert textwrap.dedent(excerpt).strip() == cpp[0].strip()
