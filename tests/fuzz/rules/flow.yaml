{parts: [{match: '[a-z]+\\d{2,}', label: hatch}], default: drop}
