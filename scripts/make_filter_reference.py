#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes docs/filters.md, the reference of every proxy and property MRNav defines, from
Proxies/*.xml (standard library only).

    python3 scripts/make_filter_reference.py > docs/filters.md
    python3 scripts/make_filter_reference.py --check docs/filters.md

With --check it compares the file with what it would write and exits 1, with one line saying how
to regenerate it, when they differ (the Unit.FilterReference test).

A proxy of the sources, filters or readers group is documented with the properties it inherits
through base_proxygroup/base_proxyname, merged as ParaView's proxy definition manager merges
them: the base's properties first, then the proxy's own (a property of the same name replaces
the base's only when it says override="1"), and the proxy's own Documentation. The base proxies
themselves (the mrnav_internal group) are not shown. pvpython names are made as
paraview.make_name_valid makes them: the label (or the XML name) without the characters that
are not ASCII letters, digits or underscores, with an "a" in front when it then does not start
with a letter.
"""
import argparse
import glob
import os
import re
import string
import sys
import xml.etree.ElementTree as ET

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
USER_GROUPS = ("sources", "filters", "readers")
PROPERTY_TYPES = {
    "IntVectorProperty": "int",
    "DoubleVectorProperty": "double",
    "IdTypeVectorProperty": "idtype",
    "StringVectorProperty": "string",
    "InputProperty": "input",
    "ProxyProperty": "proxy",
    "DoubleMapProperty": "double map",
}
REGENERATE = "python3 scripts/make_filter_reference.py > docs/filters.md"


def make_name_valid(name):
    """paraview.make_name_valid (ParaView 5.11): how paraview.simple names proxies and properties."""
    if not name:
        return None
    valid = "_" + string.ascii_letters + string.digits
    name = "".join(c for c in name if c in valid)
    if name and not name[0].isalpha():
        name = "a" + name
    return name


def collapse(text):
    return " ".join((text or "").split())


def cell(text):
    """A markdown table cell: one line, | escaped, < and > as entities."""
    text = collapse(text).replace("|", "\\|").replace("<", "&lt;").replace(">", "&gt;")
    return text or " "


def prose(text):
    return collapse(text).replace("<", "&lt;").replace(">", "&gt;")


def slug(heading):
    """The anchor GitHub (and GitLab) give a heading."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def load():
    """Every proxy definition, keyed by (group, name), with the file it comes from, in file order."""
    definitions = {}
    order = []
    for path in sorted(glob.glob(os.path.join(SOURCE, "Proxies", "*.xml"))):
        root = ET.parse(path).getroot()
        for group in root.iter("ProxyGroup"):
            for proxy in group:
                if not proxy.tag.endswith("Proxy") or not proxy.get("name"):
                    continue
                key = (group.get("name"), proxy.get("name"))
                if key in definitions:
                    sys.exit(f"{os.path.relpath(path, SOURCE)}: {key[0]}/{key[1]} is defined twice")
                definitions[key] = (proxy, os.path.relpath(path, SOURCE))
                order.append(key)
    return definitions, order


def own_properties(proxy):
    return [child for child in proxy if child.tag in PROPERTY_TYPES]


def hierarchy(definitions, key):
    """[base of bases, ..., the proxy itself]."""
    chain = []
    while key:
        if key not in definitions:
            sys.exit(f"base proxy {key[0]}/{key[1]} is not defined in Proxies/*.xml")
        proxy = definitions[key][0]
        chain.append((key, proxy))
        base = (proxy.get("base_proxygroup"), proxy.get("base_proxyname"))
        key = base if all(base) else None
    return list(reversed(chain))


def merged(definitions, key):
    """(properties as [(element, the proxy name defining it)], documentation element, hints elements)."""
    properties, documentation, hints = [], None, []
    for (_, name), proxy in hierarchy(definitions, key):
        for prop in own_properties(proxy):
            same = [i for i, (p, _) in enumerate(properties) if p.get("name") == prop.get("name")]
            if same:
                if not prop.get("override"):
                    sys.exit(f"{name}: property {prop.get('name')} repeats its base's without override=\"1\"")
                properties[same[0]] = (prop, name)
            else:
                properties.append((prop, name))
        if proxy.find("Documentation") is not None:
            documentation = proxy.find("Documentation")
        hints.extend(proxy.findall("Hints"))
    return properties, documentation, hints


def enumeration(prop):
    domain = prop.find("EnumerationDomain")
    if domain is None:
        return {}
    return {entry.get("value"): entry.get("text") for entry in domain.findall("Entry")}


def default_text(prop):
    kind = PROPERTY_TYPES[prop.tag]
    if kind in ("input", "proxy"):
        return "—"
    if prop.get("information_only") == "1":
        return "— (read only)"
    values = prop.get("default_values")
    if values is None:
        if kind == "string":
            return "(empty)"
        return "—" if prop.get("number_of_elements", "1") == "0" else "0"
    if kind == "string":
        return f"`{values}`" if values else "(empty)"
    entries = enumeration(prop)
    if entries:
        return ", ".join(f"{v} ({entries[v]})" if v in entries else v for v in values.split())
    if prop.find("BooleanDomain") is not None:
        return ", ".join(f"{v} ({'on' if v != '0' else 'off'})" for v in values.split())
    return " ".join(values.split())


def elements_text(prop):
    if prop.tag == "InputProperty":
        return "many" if prop.get("multiple_input") == "1" else "1"
    if prop.get("repeatable") == "1" or prop.get("repeat_command") == "1":
        per = int(prop.get("number_of_elements_per_command", "1"))
        entries = int(prop.get("number_of_elements", "0")) // per
        text = "list" if per == 1 else f"list of {per}-value entries"
        if prop.get("information_only") == "1":
            return text
        return f"{text} ({entries or 'none'} by default)"
    return prop.get("number_of_elements", "1")


def input_arrays(prop, properties):
    """The InputArrayDomain an ArrayListDomain of `prop` refers to, as text."""
    domain = prop.find("ArrayListDomain")
    wanted = domain.get("input_domain_name")
    required = domain.find("RequiredProperties")
    inputs = [p.get("name") for p in required.findall("Property") if p.get("function") == "Input"] if required is not None else []
    for other, _ in properties:
        if other.get("name") in inputs:
            for arrays in other.findall("InputArrayDomain"):
                if arrays.get("name") == wanted:
                    return array_kind(arrays), other.get("name")
    return "arrays", inputs[0] if inputs else "the input"


def array_kind(arrays):
    kind = arrays.get("attribute_type", "any")
    components = arrays.get("number_of_components")
    text = f"{kind} arrays" if kind != "any" else "arrays"
    if components:
        text += f" of {components} component" + ("s" if components != "1" else "")
    return text


def domain_text(prop, properties):
    parts = []
    if prop.tag == "InputProperty":
        types = [t.get("value") for t in prop.iter("DataType")]
        parts.append(("data: " + ", ".join(types)) if types else "any data")
        if prop.get("port_index"):
            parts.append(f"input port {prop.get('port_index')}")
        hints = prop.find("Hints")
        if hints is not None and hints.find("Optional") is not None:
            parts.append("optional")
        for arrays in prop.findall("InputArrayDomain"):
            text = array_kind(arrays)
            parts.append(f"{text} ({'optional' if arrays.get('optional') == '1' else 'needed'})")
    for domain in prop:
        tag = domain.tag
        if tag in ("IntRangeDomain", "DoubleRangeDomain"):
            bounds = []
            if domain.get("min") is not None:
                bounds.append("min " + " ".join(domain.get("min").split()))
            if domain.get("max") is not None:
                bounds.append("max " + " ".join(domain.get("max").split()))
            parts.append("range: " + (", ".join(bounds) if bounds else "any"))
        elif tag == "EnumerationDomain":
            parts.append("enumeration: " + ", ".join(f"{e.get('text')} = {e.get('value')}" for e in domain.findall("Entry")))
        elif tag == "BooleanDomain":
            parts.append("boolean (0 off, 1 on)")
        elif tag == "ArrayListDomain":
            kind, source = input_arrays(prop, properties)
            text = f"{kind} of {source}"
            if domain.get("none_string"):
                text += f", first entry `{domain.get('none_string')}`"
            parts.append(text)
        elif tag == "FileListDomain":
            hints = prop.find("Hints")
            folder = hints is not None and hints.find("UseDirectoryName") is not None
            text = "a folder" if folder else "a file name"
            chooser = hints.find("FileChooser") if hints is not None else None
            if chooser is not None and chooser.get("extensions"):
                text += " (" + ", ".join(f".{e}" for e in chooser.get("extensions").split()) + ")"
            parts.append(text)
        elif tag.endswith("Domain") and tag not in ("ProxyGroupDomain", "DataTypeDomain", "InputArrayDomain"):
            parts.append(tag)
    return "; ".join(parts) if parts else "any"


def condition(decorator, labels):
    """A PropertyWidgetDecorator as text: 'SmoothingMethod is Spline'."""
    if decorator.get("type") == "CompositeDecorator":
        expression = decorator.find("Expression")
        if expression is None:
            return ""
        join = expression.get("type", "and")
        inner = expression.findall("PropertyWidgetDecorator")
        simple = [d for d in inner if d.get("type") == "GenericDecorator" and d.get("inverse") != "1"]
        if join == "or" and len(simple) == len(inner) and len({d.get("property") for d in inner}) == 1:
            # One property taking any of several values: "P is A or B".
            name = inner[0].get("property")
            values = [v for d in inner for v in d.get("value", d.get("values", "")).split()]
            return f"{name} is " + " or ".join(labels.get(name, {}).get(v, v) for v in values)
        texts = [c for c in (condition(d, labels) for d in inner) if c]
        return f" {join} ".join(texts)
    if decorator.get("type") != "GenericDecorator" or not decorator.get("property"):
        return ""
    name = decorator.get("property")
    values = decorator.get("value", decorator.get("values", "")).split()
    names = labels.get(name, {})
    shown = " or ".join(names.get(v, v) for v in values)
    verb = "is not" if decorator.get("inverse") == "1" else "is"
    return f"{name} {verb} {shown}"


def visibility_text(prop, labels):
    if prop.get("information_only") == "1":
        text = "never (information)"
    else:
        text = prop.get("panel_visibility", "default")
    hints = prop.find("Hints")
    if hints is not None:
        for decorator in hints.findall("PropertyWidgetDecorator"):
            mode = decorator.get("mode", "visibility")
            if decorator.get("type") == "CompositeDecorator":
                inner = decorator.find("Expression/PropertyWidgetDecorator")
                mode = inner.get("mode", "visibility") if inner is not None else mode
            when = condition(decorator, labels)
            if when:
                text += f"; {'shown' if mode == 'visibility' else 'enabled'} when {when}"
    return text


def proxy_section(key, definitions, out):
    proxy, path = definitions[key]
    group, name = key
    label = proxy.get("label") or name
    properties, documentation, hints = merged(definitions, key)
    chain = hierarchy(definitions, key)
    out.append(f"## {label}")
    out.append("")
    rows = [
        ("pvpython", f"`{make_name_valid(label)}(...)`"),
        ("XML name", f"`{name}` (group `{group}`, `{path}`)"),
        ("VTK class", f"`{proxy.get('class')}`"),
    ]
    if len(chain) > 1:
        rows.append(("Inherits from", ", ".join(f"`{k[1]}` (group `{k[0]}`)" for k, _ in reversed(chain[:-1]))))
    menus = [m.get("category") for h in hints for m in h.findall("ShowInMenu") if m.get("category")]
    menu_root = "Sources" if group == "sources" else "Filters"
    rows.append(("Menu", f"{menu_root} > {menus[0]}" if menus else "— (no menu category)"))
    for h in hints:
        for reader in h.findall("ReaderFactory"):
            extensions = ", ".join(f".{e}" for e in reader.get("extensions", "").split())
            rows.append(("Reader", f"File > Open: {extensions} ({prose(reader.get('file_description'))})"))
    ports = proxy.findall("OutputPort")
    if ports:
        rows.append(("Outputs", ", ".join(f"{p.get('index')}: {p.get('name')}" for p in sorted(ports, key=lambda p: int(p.get("index", "0"))))))
    if documentation is not None:
        if documentation.get("short_help"):
            rows.append(("Short help", prose(documentation.get("short_help"))))
        if documentation.get("long_help"):
            rows.append(("Long help", prose(documentation.get("long_help"))))
    out.append("| | |")
    out.append("|---|---|")
    for field, value in rows:
        out.append(f"| {field} | {value.replace('|', chr(92) + '|')} |")
    out.append("")
    if documentation is not None and collapse(documentation.text):
        out.append(prose(documentation.text))
        out.append("")
    labels = {p.get("name"): enumeration(p) for p, _ in properties}
    out.append(f"{len(properties)} properties" + (" (inherited ones name their proxy):" if len(chain) > 1 else ":"))
    out.append("")
    out.append("| Name | Label | Type | Elements | Default | Domain | Panel | Documentation |")
    out.append("|---|---|---|---|---|---|---|---|")
    for prop, owner in properties:
        pname = prop.get("name")
        plabel = prop.get("label")
        python = make_name_valid(plabel or pname)
        name_cell = f"`{pname}`"
        if python != pname:
            name_cell += f" (pvpython `{python}`)"
        if owner != name:
            name_cell += f" ({owner})"
        doc = prop.find("Documentation")
        out.append("| " + " | ".join([
            cell(name_cell),
            cell(plabel or "—"),
            PROPERTY_TYPES[prop.tag],
            cell(elements_text(prop)),
            cell(default_text(prop)),
            cell(domain_text(prop, properties)),
            cell(visibility_text(prop, labels)),
            cell(doc.text if doc is not None else ""),
        ]) + " |")
    out.append("")


def reference():
    definitions, order = load()
    shown = [key for key in order if key[0] in USER_GROUPS and definitions[key][0].find("Deprecated") is None]
    renamed = [key for key in order if definitions[key][0].find("Deprecated") is not None]
    out = [
        "# MRNav filter reference",
        "",
        "Every source, reader and filter the MRNav plugin adds to ParaView, with every property, as",
        "`Proxies/*.xml` defines them. This file is generated by `scripts/make_filter_reference.py`;",
        f"do not edit it by hand but regenerate it (`{REGENERATE}`).",
        "The `Unit.FilterReference` test fails when it is out of date.",
        "",
        "In pvpython a proxy is called by its label without spaces and punctuation (the pvpython",
        "column below), and a property is set by its label the same way (the XML name where no",
        "label is given), e.g. `CenterlinePCHIP(Input=lines, StepLength=0.1)`. An",
        "enumeration takes its entry's text (`CurvatureMethod=\"Smooth\"`) or value. *Panel* is the",
        "property's visibility in the Properties panel: `default`, `advanced` (behind the gear",
        "button) or `never`, and when a decorator shows it only for some settings of another property.",
        "",
        "## Contents",
        "",
    ]
    for key in shown:
        proxy = definitions[key][0]
        label = proxy.get("label") or key[1]
        documentation = merged(definitions, key)[1]
        short = documentation.get("short_help") if documentation is not None else ""
        out.append(f"- [{label}](#{slug(label)}) (`{key[1]}`, {key[0]}): {prose(short)}")
    out.append("")
    for key in shown:
        proxy_section(key, definitions, out)
    if renamed:
        out += ["## Old names", "",
                "Names kept for one release so that old scripts still run; each makes the same filter and",
                "warns with its new name.", "",
                "| old pvpython name | new name | removed in |", "| --- | --- | --- |"]
        for key in renamed:
            proxy = definitions[key][0]
            old = re.sub(r"\W", "", proxy.get("label") or key[1])
            new = proxy.get("base_proxyname")
            removed = proxy.find("Deprecated").get("to_remove_in").split(" with ")[-1]
            out.append(f"| `{old}` | [`{new}`](#{slug(definitions[(proxy.get('base_proxygroup'), new)][0].get('label'))}) | {removed} |")
        out.append("")
    return "\n".join(out).rstrip("\n") + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", metavar="FILE", help="exit 1 when FILE differs from the reference")
    options = parser.parse_args()
    text = reference()
    if options.check:
        try:
            with open(options.check, encoding="utf-8") as f:
                current = f.read()
            reason = "is out of date with Proxies/*.xml"
        except OSError as error:
            current = None
            reason = f"cannot be read ({error.strerror})"
        if current != text:
            print(f"{options.check} {reason}: regenerate it with `{REGENERATE}` "
                  "(from the source folder) and commit it.", file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
