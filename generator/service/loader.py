"""Load a service file: safe parse, XSD validation, conversion to SI dataclasses.

XML stops here. `load_service_file` returns a `ServiceFile`; every user error is
a StrapcalError naming the file, the line, the element path and the reason. The
conversion of each part lives in `device_xml`, `interface_xml`, `stand_xml`,
`expand` (the plan) and `settings_xml`.
"""

from __future__ import annotations

import dataclasses
import hashlib

from strapcal.service import ServiceFile
from strapcal.service.certificate_xml import with_certificate
from strapcal.service.device_xml import device_from_xml
from strapcal.service.expand import expand_plan
from strapcal.service.interface_xml import check_ranges, interface_from_xml
from strapcal.service.plan_bounds import check_bounds
from strapcal.service.plan_check import check_plan
from strapcal.service.settings_xml import model_from_xml, protocol_from_xml
from strapcal.service.stand_model import with_error_model
from strapcal.service.stand_xml import stand_from_xml
from strapcal.service.temperature_accuracy_xml import temperature_accuracy_from_xml
from strapcal.service.xmlsafe import child, parse_bytes, read_bytes, validate

XSD = "servicefile.xsd"


def load_service_file(path: str) -> ServiceFile:
    """Load and validate the service file at `path`; all values in SI."""
    path = str(path)
    data = read_bytes(path)
    tree = parse_bytes(data, path)
    validate(tree, XSD, path)
    root = tree.getroot()
    device = device_from_xml(child(root, "device"), path)
    interface = interface_from_xml(child(root, "interface"), device, path)
    stand = with_error_model(stand_from_xml(child(root, "stand"), path), child(root, "stand"), path)
    stand = dataclasses.replace(
        stand, temperature_accuracy=temperature_accuracy_from_xml(child(root, "stand"), path)
    )
    plan = expand_plan(child(root, "plan"), stand, path)
    model = model_from_xml(child(root, "model"), device, path)
    service = ServiceFile(
        path,
        hashlib.sha256(data).hexdigest(),
        device,
        interface,
        stand,
        plan,
        model,
        protocol_from_xml(child(root, "protocol")),
    )
    service = with_certificate(service, root, path)
    check_ranges(child(root, "interface"), service, path)
    check_bounds(service, root, path)
    check_plan(service, child(root, "plan"), path)
    return service
