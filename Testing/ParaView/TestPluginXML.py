"""The plugin's server-manager XML (Plugin/xmls/*.xml) cannot drift from the C++ classes. For
every proxy: the class exists in the wrapped module; its short help is the header's @brief; every
property's command (and clean command) is a method of the class; its default is what a new
object's getter returns; a range domain is the setter's clamp range (vtkSetClampMacro's
Get<Name>MinValue/MaxValue) and a clamped setter has one (ParaView has no vtkIdType range domain,
so a vtkIdType setter clamped to VTK_ID_MAX needs none); an enumeration's entries are the class's
Set<Name>To...() choices, entry "Some Text" being Set<Name>ToSomeText(), which sets its value,
plus "Custom" (the class's CUSTOM, which SetWeights selects) where the class has one; an input
array's default (split at its default_values_delimiter, without which ParaView keeps it as one
string) is the array (index, association, name) the constructor chose with
SetInputArrayToProcess; a weight list sent only when given has as many elements per command as
GetWeights() returns; a label is the name with spaces (paraview.simple's name for the property
is the label without them). Every filter of the module (a concrete class with an input) has a proxy.
Filters are in the PartAware menu category; readers declare their extensions, and the mesh reader
those of File > Open (.off .ply .stl .obj). A compound proxy (a chain of the plugin's proxies) is
made of proxies the plugin declares, with unique ids and names; each property it sets is one of
that proxy's, each link names another of its proxies and an output port that proxy has; it
exposes one input and properties the proxies have, under their own names, and an output port
that exists. A deliberately broken XML must fail the same checks. Runs with plain Python and the
wrapped `partaware` package (both builds).
Usage: python3 TestPluginXML.py [SOURCE_DIR]"""
import glob
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import partaware
from vtkmodules.vtkCommonDataModel import vtkDataObject

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..")
VECTOR_PROPERTIES = ("IntVectorProperty", "DoubleVectorProperty", "IdTypeVectorProperty",
                     "StringVectorProperty")


def header_brief(class_name):
    path = os.path.join(SOURCE, "Filters", class_name + ".h")
    with open(path, encoding="utf-8") as f:
        match = re.search(r"@brief\s+(.*?)\n\s*\*\s*\n", f.read(), re.S)
    return " ".join(match.group(1).replace("*", " ").split()) if match else None


def normalised(text):
    text = " ".join((text or "").split()).rstrip(".")
    return text[:1].lower() + text[1:]


def parse_values(text, kind):
    words = (text or "").split()
    if kind == "StringVectorProperty":
        return words
    if kind == "DoubleVectorProperty":
        return [float(w) for w in words]
    return [int(w) for w in words]


def same(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-12)
    return a == b


def check_property(cls, proxy_name, prop, report):
    kind = prop.tag
    name = prop.get("name")
    command = prop.get("command")
    where = "%s.%s" % (proxy_name, name)
    # paraview.simple names a property by its label without spaces: keep that the C++ name
    label = prop.get("label")
    report(label is None or label.replace(" ", "") == name,
           "%s: the label %r makes paraview.simple call it %s" % (where, label,
                                                                  (label or "").replace(" ", "")))
    if not report(command and hasattr(cls, command),
                  "%s: the class has no method %s" % (where, command)):
        return
    if prop.get("clean_command"):
        report(hasattr(cls, prop.get("clean_command")),
               "%s: the class has no method %s" % (where, prop.get("clean_command")))
    if kind == "InputProperty":
        return
    obj = cls()
    if command == "SetInputArrayToProcess":  # (idx, port, connection, association, name)
        if not report(prop.get("number_of_elements") == "5",
                      "%s: SetInputArrayToProcess takes 5 elements" % where):
            return
        # ParaView splits a string vector's default only at default_values_delimiter; without
        # one the whole text becomes a single element
        delimiter = prop.get("default_values_delimiter")
        words = (prop.get("default_values") or "").split(delimiter) if delimiter else []
        if not report(len(words) == 5, "%s: the default is not (idx;port;conn;assoc;name) with "
                      "a default_values_delimiter" % where):
            return
        info = obj.GetInputArrayInformation(int(words[0]))
        chosen = [info.Get(vtkDataObject.FIELD_ASSOCIATION()), info.Get(vtkDataObject.FIELD_NAME())]
        report([int(words[3]), words[4]] == chosen, "%s: XML default array %s, the class's %s"
               % (where, words[3:], chosen))
        return
    if prop.get("repeat_command") == "1" and not command.startswith("Add"):
        # sent only when given (no default), so that it cannot override another property
        per = int(prop.get("number_of_elements_per_command") or 0)
        report(prop.get("number_of_elements") == "0" and not prop.get("default_values"),
               "%s: a list sent only when given has no default" % where)
        getter = "Get" + command[3:]
        report(hasattr(obj, getter) and len(getattr(obj, getter)()) == per,
               "%s: %d elements per command, %s returns another count" % (where, per, getter))
        return
    # the value a new object holds, through the getter that matches the command
    if prop.get("repeat_command") == "1" and command.startswith("Add"):
        item = command[3:]
        count, getter = "GetNumberOf%ss" % item, "Get" + item
        if not report(hasattr(obj, count) and hasattr(obj, getter),
                      "%s: no %s/%s to read the default" % (where, count, getter)):
            return
        current = [getattr(obj, getter)(i) for i in range(getattr(obj, count)())]
        base = item + "s"
    else:
        base = command[3:]
        getter = "Get" + base
        if not report(command.startswith("Set") and hasattr(obj, getter),
                      "%s: no getter %s for %s" % (where, getter, command)):
            return
        current = getattr(obj, getter)()
        if current is None:  # an unset string: no default in the XML either
            current = []
        elif not isinstance(current, (tuple, list)):  # vectors (GetWeights) come as tuples
            current = [current]
        current = list(current)
    default = parse_values(prop.get("default_values"), kind)
    report(len(default) == len(current) and all(same(a, b) for a, b in zip(default, current)),
           "%s: XML default %s, the class's %s" % (where, default, current))
    # ranges: the XML's against the setter's clamp
    low_name, high_name = "Get%sMinValue" % base, "Get%sMaxValue" % base
    clamped = hasattr(obj, low_name) and hasattr(obj, high_name)
    low = getattr(obj, low_name)() if clamped else None
    high = getattr(obj, high_name)() if clamped else None
    ranges = [d for d in prop if d.tag in ("IntRangeDomain", "DoubleRangeDomain")]
    enums = [d for d in prop if d.tag == "EnumerationDomain"]
    id_type_unbounded = (kind == "IdTypeVectorProperty" and clamped and
                         high == 9223372036854775807)
    if clamped and not id_type_unbounded:
        report(ranges or enums, "%s: the setter clamps to [%s, %s], the XML has no domain"
               % (where, low, high))
    for domain in ranges:
        xml_low = parse_values(domain.get("min"), kind)
        xml_high = parse_values(domain.get("max"), kind)
        report(clamped and xml_low and xml_high and same(xml_low[0], low) and
               same(xml_high[0], high),
               "%s: XML range [%s, %s], the setter's [%s, %s]"
               % (where, domain.get("min"), domain.get("max"), low, high))
    for domain in enums:
        values = sorted(int(e.get("value")) for e in domain)
        report(clamped and all(low <= v <= high for v in values),
               "%s: enumeration values %s outside the setter's range [%s, %s]"
               % (where, values, low, high))
        # every Set<Name>To...() choice of the class is an entry (and each entry one of them)
        choices = set()
        for helper in (m for m in dir(obj) if m.startswith("Set%sTo" % base)):
            getattr(obj, helper)()
            choices.add(getattr(obj, getter)())
        custom = getattr(cls, "CUSTOM", None) if hasattr(obj, "SetWeights") else None
        custom_entries = [e for e in domain if e.get("text") == "Custom"]
        for entry in custom_entries:
            report(custom is not None and int(entry.get("value")) == custom,
                   "%s: entry Custom is not the class's CUSTOM %s" % (where, custom))
        report(choices | {int(e.get("value")) for e in custom_entries} == set(values),
               "%s: the class's choices %s, the XML's entries %s"
               % (where, sorted(choices), values))
        for entry in domain:
            if entry in custom_entries:
                continue
            helper = "Set%sTo%s" % (base, re.sub(r"[^A-Za-z0-9]", "", entry.get("text")))
            if report(hasattr(obj, helper), "%s: no %s for entry '%s'"
                      % (where, helper, entry.get("text"))):
                getattr(obj, helper)()
                report(getattr(obj, getter)() == int(entry.get("value")),
                       "%s: %s() does not set %s" % (where, helper, entry.get("value")))


def definitions(paths):
    """(group, name) -> the SourceProxy element, of every proxy the files declare."""
    found = {}
    for path in paths:
        root = ET.parse(path).getroot()
        for group in root.findall("./ProxyGroup"):
            for proxy in group.findall("SourceProxy"):
                found[(group.get("name"), proxy.get("name"))] = proxy
    return found


def output_ports(proxy):
    """The output port indices of a SourceProxy element (one port, 0, when it declares none)."""
    ports = [int(p.get("index")) for p in proxy.findall("OutputPort")]
    return ports or [0]


def property_names(proxy):
    return {p.get("name") for p in proxy if p.tag in VECTOR_PROPERTIES + ("InputProperty",)}


def check_compound(compound, declared, report):
    """A CompoundSourceProxy: a chain of the plugin's own proxies (see the module docstring)."""
    name = compound.get("name")
    doc = compound.find("Documentation")
    report(doc is not None and doc.get("short_help"), "%s: no short help" % name)
    hints = compound.find("Hints")
    menu = hints.find("ShowInMenu") if hints is not None else None
    report(menu is not None and menu.get("category") == "PartAware",
           "%s: not in the PartAware menu category" % name)
    members = {}  # id -> (compound_name, the member's SourceProxy element)
    names = {}  # compound_name -> the member's SourceProxy element
    for member in compound.findall("Proxy"):
        key = (member.get("group"), member.get("type"))
        where = "%s/%s" % (name, member.get("compound_name"))
        definition = declared.get(key)
        report(definition is not None, "%s: the plugin declares no proxy %s" % (where, key))
        report(member.get("id") and member.get("id") not in members,
               "%s: a missing or repeated id %r" % (where, member.get("id")))
        report(member.get("compound_name") and member.get("compound_name") not in names,
               "%s: a missing or repeated compound_name" % where)
        members[member.get("id")] = (member.get("compound_name"), definition)
        names[member.get("compound_name")] = definition
    inputs_set = set()
    for member in compound.findall("Proxy"):
        where = "%s/%s" % (name, member.get("compound_name"))
        definition = members[member.get("id")][1]
        for prop in member.findall("Property"):
            # ParaView ignores a property the proxy does not have: this check is the only one
            report(definition is not None and prop.get("name") in property_names(definition),
                   "%s: sets %s, which the proxy does not have" % (where, prop.get("name")))
            if prop.get("name") == "Input":
                inputs_set.add(member.get("compound_name"))
            for link in prop.findall("Proxy"):
                source = members.get(link.get("value"), (None, None))[1]
                report(source is not None and link.get("value") != member.get("id"),
                       "%s.%s: links to no other proxy of the chain (id %r)"
                       % (where, prop.get("name"), link.get("value")))
                report(source is not None and
                       int(link.get("output_port") or 0) in output_ports(source),
                       "%s.%s: output port %r of id %s does not exist"
                       % (where, prop.get("name"), link.get("output_port"), link.get("value")))
    exposed_inputs = []
    for prop in compound.findall("./ExposedProperties/Property"):
        where = "%s.%s" % (name, prop.get("exposed_name"))
        source = names.get(prop.get("proxy_name"))
        report(source is not None, "%s: exposes a property of %r, which is not in the chain"
               % (where, prop.get("proxy_name")))
        report(source is not None and prop.get("name") in property_names(source),
               "%s: %s has no property %s" % (where, prop.get("proxy_name"), prop.get("name")))
        report(prop.get("exposed_name") == prop.get("name"),
               "%s: exposed under another name than %s's %s"
               % (where, prop.get("proxy_name"), prop.get("name")))
        if prop.get("name") == "Input":
            exposed_inputs.append(prop.get("proxy_name"))
    report(len(exposed_inputs) == 1 and exposed_inputs[0] not in inputs_set,
           "%s: exposes %d inputs (one, of the first proxy of the chain)"
           % (name, len(exposed_inputs)))
    report(set(names) == inputs_set | set(exposed_inputs),
           "%s: a proxy of the chain without an input" % name)
    ports = compound.findall("OutputPort")
    report(ports, "%s: no output port" % name)
    for port in ports:
        source = names.get(port.get("proxy"))
        report(source is not None and int(port.get("port_index") or -1) in output_ports(source),
               "%s: output port %r of %r does not exist"
               % (name, port.get("port_index"), port.get("proxy")))


def check_file(path, report, classes=None, declared=None):
    root = ET.parse(path).getroot()
    proxies = root.findall("./ProxyGroup/SourceProxy")
    compounds = root.findall("./ProxyGroup/CompoundSourceProxy")
    report(proxies or compounds, "%s declares no proxy" % path)
    for compound in compounds:
        check_compound(compound, declared or {}, report)
    if classes is not None:
        classes.update(p.get("class") for p in proxies)
    for proxy in proxies:
        group = root.find("./ProxyGroup").get("name")
        name, class_name = proxy.get("name"), proxy.get("class")
        cls = getattr(partaware, class_name, None)
        if not report(cls is not None, "%s: no class %s in partaware" % (name, class_name)):
            continue
        doc = proxy.find("Documentation")
        brief = header_brief(class_name)
        report(doc is not None and brief and
               normalised(doc.get("short_help")) == normalised(brief),
               "%s: short_help %r is not the header's @brief %r"
               % (name, doc.get("short_help") if doc is not None else None, brief))
        hints = proxy.find("Hints")
        if group == "sources":
            factory = hints.find("ReaderFactory") if hints is not None else None
            report(factory is not None and factory.get("extensions"),
                   "%s: a reader without ReaderFactory extensions" % name)
        else:
            menu = hints.find("ShowInMenu") if hints is not None else None
            report(menu is not None and menu.get("category") == "PartAware",
                   "%s: not in the PartAware menu category" % name)
        for prop in proxy:
            if prop.tag in VECTOR_PROPERTIES + ("InputProperty",):
                check_property(cls, name, prop, report)


class Report:
    def __init__(self, quiet=False):
        self.checks = 0
        self.failures = []
        self.quiet = quiet

    def __call__(self, ok, message):
        self.checks += 1
        if not ok:
            self.failures.append(message)
            if not self.quiet:
                print("FAIL:", message)
        return bool(ok)


files = sorted(glob.glob(os.path.join(SOURCE, "Plugin", "xmls", "*.xml")))
report = Report()
report(files, "no XML files in %s/Plugin/xmls" % SOURCE)
declared = set()
proxies = definitions(files)
for path in files:
    check_file(path, report, declared, proxies)

# every filter of the module has a proxy
for class_name in sorted(n for n in dir(partaware) if n.startswith("vtkPartAware")):
    try:
        obj = getattr(partaware, class_name)()
    except TypeError:  # abstract
        continue
    if hasattr(obj, "GetNumberOfInputPorts") and obj.GetNumberOfInputPorts() > 0:
        report(class_name in declared, "%s has no proxy in Plugin/xmls" % class_name)
readers = [p for p in proxies.values() if p.get("class") == "vtkPartAwareMeshReader"]
factory = readers[0].find("./Hints/ReaderFactory") if readers else None
report(factory is not None and
       sorted(factory.get("extensions").split()) == ["obj", "off", "ply", "stl"],
       "the mesh reader has no proxy for File > Open's .off .ply .stl .obj")

# the checks can fail: a broken copy of the segmentation's XML must fail each of them
broken = os.path.join(os.environ.get("TMPDIR", "/tmp"), "partaware-broken-%d.xml" % os.getpid())
with open(os.path.join(SOURCE, "Plugin", "xmls", "Segmentation.xml"), encoding="utf-8") as f:
    text = f.read()
for old, new in (('command="SetMaxParts"', 'command="SetMaximumParts"'),
                 ('default_values="150"', 'default_values="200"'),
                 ('min="0" max="256"', 'min="1" max="256"'),
                 ('text="Fuzzy"', 'text="Fuzzy Logic"'),
                 ('<Entry value="1" text="Fuzzy"/>', ''),
                 ('short_help="Cut', 'short_help="Split'),
                 ('0;0;0;1;VolumetricShapeImage', '0;0;0;1;VSI'),
                 ('default_values_delimiter=";" ', ''),
                 ('text="Custom"', 'text="Automatic"'),
                 ('number_of_elements_per_command="4"', 'number_of_elements_per_command="3"'),
                 ('<Entry value="3" text="Geodesic"/>', ''),
                 ('label="Max Parts"', 'label="Maximum Parts"')):
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text.replace(old, new))
    probe = Report(quiet=True)
    check_file(broken, probe)
    report(probe.failures, "a broken XML (%s -> %s) passed the checks" % (old, new))
with open(os.path.join(SOURCE, "Plugin", "xmls", "SegmentationOneStep.xml"),
          encoding="utf-8") as f:
    text = f.read()
for old, new in (('type="PartAwareVolumetricShapeImage"', 'type="PartAwareVSI"'),
                 ('id="3"', 'id="2"'),
                 ('compound_name="Segmentation"', 'compound_name="VolumetricShapeImage"'),
                 ('<Property name="Input" number_of_elements="1">\n          <Proxy value="2"',
                  '<Property name="Inputs" number_of_elements="1">\n          <Proxy value="2"'),
                 ('<Proxy value="2" output_port="0"/>', '<Proxy value="7" output_port="0"/>'),
                 ('<Proxy value="1" output_port="0"/>', '<Proxy value="1" output_port="2"/>'),
                 ('name="NumberOfParts" proxy_name', 'name="NumberParts" proxy_name'),
                 ('proxy_name="Segmentation" exposed_name="MaxParts"',
                  'proxy_name="Segmenter" exposed_name="MaxParts"'),
                 ('exposed_name="NumberOfParts"', 'exposed_name="Parts"'),
                 ('<Property name="Input" proxy_name="ReferencePoints" exposed_name="Input"/>', ''),
                 ('port_index="0"', 'port_index="1"'),
                 ('proxy="Segmentation" port_index', 'proxy="Segment" port_index'),
                 ('<ShowInMenu category="PartAware"/>', '')):
    if not report(old in text, "the broken compound XML's %r is not in the file" % old):
        continue
    with open(broken, "w", encoding="utf-8") as f:
        f.write(text.replace(old, new, 1))
    probe = Report(quiet=True)
    check_file(broken, probe, declared=proxies)
    report(probe.failures, "a broken compound XML (%s -> %s) passed the checks" % (old, new))
os.remove(broken)

failed = len(report.failures)
print("%d passed, %d failed (%d XML files)" % (report.checks - failed, failed, len(files)))
sys.exit(1 if failed else 0)
