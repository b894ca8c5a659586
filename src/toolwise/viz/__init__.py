"""Pictures and reports made from finished results."""
