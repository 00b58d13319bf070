"""The Digital Calibration Certificate (PTB DCC 3.3.0 XML): the certificate's machine twin."""
