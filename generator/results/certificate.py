"""The results header's certificate record: what the service file's <certificate> said.

Kept as the service file gave it (the number already formatted), so a renderer needs
only the results file to print a certificate (ISO/IEC 17025 §7.8.2) and its DCC twin.
The record is the service file's frozen settings themselves: a field-for-field copy
would be a second definition to keep in step.
"""

from __future__ import annotations

from strapcal.service.certificate import CertificateSettings

CertificateRecord = CertificateSettings
