"""Build the documentation site of p2geom into one directory of static HTML,
offline, from the sources that exist:

- the man pages, rendered by mandoc (-T html), with an index of their names;
- the Python API reference, generated from the docstrings of the package;
- the guide (docs/pages/guide.md), whose programs (docs/guide/) are run here
  and shown as they are;
- the gallery: each docs/gallery/*.py is run, its picture written, and shown
  with its caption (the docstring) and its code;
- docs/pages/index.md, the front page.

Every relative link and picture of the result is checked to exist.

    python3 docs/build_site.py --out DIR --cli build/tools/p2geom \
        --rectify-c build/docs/guide_rectify --version 1.2.0

(`ninja -C build docs` runs it into build/docs/html, with the build tree's
Python module on PYTHONPATH.)
"""
import argparse
import html
import inspect
import pathlib
import re
import shutil
import subprocess
import sys

import markdown

DOCS = pathlib.Path(__file__).resolve().parent
ROOT = DOCS.parent
NAV = [("index.html", "Home"), ("guide.html", "Guide: rectifying a photograph"),
       ("gallery.html", "Gallery"), ("python.html", "Python API"), ("man/index.html", "Man pages")]
REFERENCE = ("R. Hartley and A. Zisserman, <cite>Multiple View Geometry in Computer Vision</cite>, "
             "2nd ed., Cambridge University Press, 2004, ISBN 978-0-521-54051-3")


def page(out, rel, title, body, version):
    """Write out/rel: the site's frame around body."""
    up = "../" * rel.count("/")
    nav = " · ".join(f'<a href="{up}{href}">{html.escape(name)}</a>' for href, name in NAV)
    text = f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)} — p2geom {version}</title>
<link rel="stylesheet" href="{up}style.css">
</head>
<body>
<nav>{nav}</nav>
<main>
{body}
</main>
<footer>p2geom {version}. HZ: {REFERENCE}.</footer>
</body>
</html>
"""
    path = out / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def md(text, man=frozenset()):
    """Markdown to HTML; `p2_name(3)` in code becomes a link to its page."""
    out = markdown.markdown(text, extensions=["fenced_code", "tables"])
    return re.sub(r"<code>(p2\w*)\((\d)\)</code>",
                  lambda m: (f'<a href="man/man{m.group(2)}/{m.group(1)}.{m.group(2)}.html">'
                             f"{m.group(0)}</a>" if f"man{m.group(2)}/{m.group(1)}.{m.group(2)}" in man
                             else m.group(0)), out)


def code_block(source, lang):
    return f'<pre><code class="language-{lang}">{html.escape(source)}</code></pre>'


# ---- man pages --------------------------------------------------------------

def man_pages(out, version):
    """Each page of man/man1 and man/man3 as man/manN/NAME.N.html; the index
    lists them with their one-line descriptions."""
    pages = sorted((ROOT / "man").glob("man[13]/*.[13]"))
    known = {f"{p.parent.name}/{p.name}" for p in pages}
    rows = {"1": [], "3": []}
    overview = set(re.findall(r'\bid="([^"]+)"', subprocess.run(
        ["mandoc", "-T", "html", "-O", "fragment", "man3/p2geom.3"], cwd=ROOT / "man",
        check=True, capture_output=True, text=True).stdout))
    for p in pages:
        sec = p.suffix[1:]
        rel = f"man/{p.parent.name}/{p.name}.html"
        frag = subprocess.run(["mandoc", "-T", "html", "-O", "fragment,man=../man%S/%N.%S.html",
                               str(p.relative_to(ROOT / "man"))],
                              cwd=ROOT / "man", check=True, capture_output=True, text=True).stdout

        def keep_known(m):  # a link to a page the site has; others become text
            target = m.group(1)
            name = re.match(r"\.\./(man\d)/(.+)\.html$", target)
            if name and f"{name.group(1)}/{name.group(2)}" in known:
                return m.group(0)
            return m.group(2)
        frag = re.sub(r'<a class="Xr" href="([^"]*)">(.*?)</a>', keep_known, frag, flags=re.S)
        # ".Sx Range in p2geom(3)": a section of the overview, not of this page
        own = set(re.findall(r'\bid="([^"]+)"', frag))
        frag = re.sub(r'href="#([^"]+)"', lambda m: m.group(0) if m.group(1) in own
                      or m.group(1) not in overview else
                      f'href="../man3/p2geom.3.html#{m.group(1)}"', frag)
        page(out, rel, f"{p.stem}({sec})", f'<div class="man">{frag}</div>', version)
        source = p.read_text(encoding="utf-8")
        nd = re.search(r"^\.Nd (.*)$", source, re.M)
        target = re.match(r"\.so (\S+)", source)
        if target:
            tsrc = (ROOT / "man" / target.group(1)).read_text(encoding="utf-8")
            nd = re.search(r"^\.Nd (.*)$", tsrc, re.M)
        rows[sec].append((p.stem, rel[len("man/"):], nd.group(1) if nd else ""))
    body = ["<h1>Man pages</h1>",
            "<p>Every public function has its page; <a href=\"man3/p2geom.3.html\">p2geom(3)</a> "
            "is the overview (types, conventions, status codes, the reference), "
            "<a href=\"man1/p2geom.1.html\">p2geom(1)</a> the command-line program. "
            "Installed, they are <code>man 3 p2geom</code>, <code>man p2_join</code> and "
            "<code>man 1 p2geom</code>.</p>"]
    for sec, title in (("1", "Commands (section 1)"), ("3", "Library functions (section 3)")):
        body.append(f"<h2>{title}</h2>\n<table class=\"index\">")
        for name, href, desc in rows[sec]:
            body.append(f'<tr><td><a href="{href}">{html.escape(name)}</a></td>'
                        f"<td>{html.escape(desc)}</td></tr>")
        body.append("</table>")
    page(out, "man/index.html", "Man pages", "\n".join(body), version)
    return known


# ---- Python API ---------------------------------------------------------------

API_NAMES = set()


def _role(m):
    """:class:`p2geom.Error` and the like: code, linked where the page has it."""
    target = m.group(1).lstrip("~")
    name = target[len("p2geom."):] if target.startswith("p2geom.") else target
    anchor = name if name in API_NAMES else name.split(".")[0] if name.split(".")[0] in API_NAMES \
        else None
    code = f"<code>{target}</code>"
    return f'<a href="python.html#{anchor}">{code}</a>' if anchor else code


def doc_html(doc, man):
    """A docstring as paragraphs: ``code`` and :role:`name` as code (a name
    of the API linked), p2_name as a link to its man page where the site
    has one."""
    doc = inspect.cleandoc(doc or "")
    out = []
    for para in re.split(r"\n\s*\n", doc):
        text = html.escape(para)
        text = re.sub(r"``(.+?)``", r"<code>\1</code>", text, flags=re.S)
        text = re.sub(r":(?:class|func|meth|attr|data|exc|obj|mod):`([~\w.]+)`", _role, text)
        text = re.sub(r"\b(p2_\w+)\b", lambda m: (f'<a href="man/man3/{m.group(1)}.3.html">'
                                                  f"{m.group(1)}</a>"
                                                  if f"man3/{m.group(1)}.3" in man else m.group(1)),
                      text)
        if re.match(r"^\s*[-*] ", para) or "\n    " in para:
            out.append(f"<pre class=\"doc\">{text}</pre>")
        else:
            out.append(f"<p>{text}</p>")
    return "\n".join(out)


class _Annotation(str):
    """An annotation kept as its source text (the modules use postponed
    evaluation), shown without quotes."""
    def __repr__(self):
        return str(self)


def signature(obj):
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return "(...)"

    def bare(a):
        return _Annotation(a) if isinstance(a, str) else a
    params = [p.replace(annotation=bare(p.annotation)) for p in sig.parameters.values()]
    return str(sig.replace(parameters=params, return_annotation=bare(sig.return_annotation)))


def python_api(out, version, man):
    import p2geom
    names = sorted(n for n in dir(p2geom) if not n.startswith("_")
                   and not inspect.ismodule(getattr(p2geom, n)))
    funcs = [n for n in names if inspect.isfunction(getattr(p2geom, n))
             or inspect.isbuiltin(getattr(p2geom, n))]
    classes = [n for n in names if inspect.isclass(getattr(p2geom, n))]
    errors = [n for n in classes if issubclass(getattr(p2geom, n), BaseException)]
    classes = [n for n in classes if n not in errors]
    consts = [n for n in names if n not in funcs and n not in classes and n not in errors]
    API_NAMES.update(names)
    body = ["<h1>Python API</h1>", doc_html(p2geom.__doc__, man),
            "<p>Generated from the docstrings of the installed package "
            f"(<code>p2geom.__version__</code> = {html.escape(p2geom.__version__)}); "
            "<code>help(p2geom.homography)</code> shows the same text.</p>",
            "<h2>Contents</h2><p>" + " · ".join(f'<a href="#{n}">{n}</a>' for n in names) + "</p>"]

    def entry(n, kind, obj, sig=""):
        body.append(f'<section class="api" id="{n}"><h3><code>{kind}{n}{html.escape(sig)}</code>'
                    f"</h3>{doc_html(inspect.getdoc(obj), man)}")

    body.append("<h2>Functions</h2>")
    for n in funcs:
        obj = getattr(p2geom, n)
        entry(n, "", obj, signature(obj))
        body.append("</section>")
    body.append("<h2>Classes</h2>")
    for n in classes:
        cls = getattr(p2geom, n)
        entry(n, "class ", cls)
        for m, member in sorted(vars(cls).items()):
            if m.startswith("_") or not (callable(member) or isinstance(member, (property,
                                                                                classmethod,
                                                                                staticmethod))):
                continue
            fn = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
            sig = "" if isinstance(member, property) else signature(fn)
            body.append(f'<div class="member" id="{n}.{m}"><h4><code>{n}.{m}{html.escape(sig)}'
                        f"</code></h4>{doc_html(inspect.getdoc(fn), man)}</div>")
        body.append("</section>")
    body.append("<h2>Exceptions</h2>")
    for n in errors:
        cls = getattr(p2geom, n)
        bases = ", ".join(b.__name__ for b in cls.__bases__)
        entry(n, "class ", cls, f"({bases})")
        body.append("</section>")
    body.append("<h2>Constants</h2><table class=\"index\">")
    for n in consts:
        body.append(f'<tr id="{n}"><td><code>{n}</code></td>'
                    f"<td><code>{html.escape(repr(getattr(p2geom, n)))}</code></td></tr>")
    body.append("</table>")
    page(out, "python.html", "Python API", "\n".join(body), version)
    return len(funcs) + len(classes) + len(errors)


# ---- the guide and the gallery ---------------------------------------------

def guide(out, version, cli, rectify_c, man):
    """Run docs/guide/rectify.sh (the CLI, C and Python programs, compared),
    then docs/pages/guide.md with its {{include FILE}} lines replaced by the
    files."""
    work = out / "guide"
    work.mkdir(parents=True, exist_ok=True)
    subprocess.run(["sh", str(DOCS / "guide" / "rectify.sh"), cli, rectify_c, sys.executable,
                    str(DOCS / "photo.png"), str(work)], check=True)
    for f in work.glob("*.ppm"):
        f.unlink()
    shutil.copy(DOCS / "photo.png", work / "photo.png")
    langs = {".c": "c", ".py": "python", ".sh": "sh"}

    def include(m):
        path = DOCS / m.group(1)
        return "```" + langs.get(path.suffix, "") + "\n" + path.read_text() + "```"
    text = re.sub(r"^\{\{include (\S+)\}\}$", include, (DOCS / "pages" / "guide.md").read_text(),
                  flags=re.M)
    page(out, "guide.html", "Guide: rectifying a photograph", md(text, man), version)


def gallery(out, version):
    work = out / "gallery"
    work.mkdir(parents=True, exist_ok=True)
    scripts = sorted(p for p in (DOCS / "gallery").glob("*.py") if p.stem != "draw")
    body = [md((DOCS / "pages" / "gallery.md").read_text())]
    for s in scripts:
        subprocess.run([sys.executable, str(s), str(work)], check=True)
        doc = inspect.cleandoc(re.match(r'"""(.*?)"""', s.read_text(), re.S).group(1))
        title, _, caption = doc.partition("\n")
        body.append(f'<section class="gallery" id="{s.stem}"><h2>{html.escape(title)}</h2>'
                    f'<img src="gallery/{s.stem}.png" alt="{html.escape(title)}">'
                    f"{md(caption)}<details><summary>The code: docs/gallery/{s.name}</summary>"
                    f"{code_block(s.read_text(), 'python')}</details></section>")
    draw = DOCS / "gallery" / "draw.py"
    body.append(f'<section id="draw"><h2>The drawing helpers</h2>{md(inspect.getdoc(_module_doc(draw)))}'
                f"<details><summary>docs/gallery/draw.py</summary>"
                f"{code_block(draw.read_text(), 'python')}</details></section>")
    page(out, "gallery.html", "Gallery", "\n".join(body), version)
    return len(scripts)


def _module_doc(path):
    class Doc:
        __doc__ = re.match(r'"""(.*?)"""', path.read_text(), re.S).group(1)
    return Doc


def check_links(out):
    """Every relative href and src of every page names a file of the site
    (and a #fragment an id of that page)."""
    bad = []
    ids = {}
    for f in out.rglob("*.html"):
        ids[f] = set(re.findall(r'\bid="([^"]+)"', f.read_text(encoding="utf-8")))
    for f in out.rglob("*.html"):
        for link in re.findall(r'\b(?:href|src)="([^"]+)"', f.read_text(encoding="utf-8")):
            if re.match(r"^[a-z]+:", link):
                continue
            path, _, frag = link.partition("#")
            target = (f.parent / path).resolve() if path else f
            if not target.exists():
                bad.append(f"{f.relative_to(out)}: {link}: no such file")
            elif frag and target.suffix == ".html" and frag not in ids.get(target, set()):
                bad.append(f"{f.relative_to(out)}: {link}: no id {frag!r}")
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=pathlib.Path)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--rectify-c", required=True)
    ap.add_argument("--version", required=True)
    ap.add_argument("--stamp")
    a = ap.parse_args()
    out = a.out
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    shutil.copy(DOCS / "style.css", out / "style.css")
    man = man_pages(out, a.version)
    n_api = python_api(out, a.version, man)
    guide(out, a.version, a.cli, a.rectify_c, man)
    n_gallery = gallery(out, a.version)
    index = (DOCS / "pages" / "index.md").read_text().replace("@VERSION@", a.version)
    page(out, "index.html", "p2geom", md(index, man), a.version)
    bad = check_links(out)
    for b in bad:
        print(b)
    if bad:
        return 1
    print(f"docs: {out}: {len(man)} man pages, {n_api} Python names, the guide, "
          f"{n_gallery} gallery pictures; every link resolves")
    if a.stamp:
        pathlib.Path(a.stamp).write_text(str(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
