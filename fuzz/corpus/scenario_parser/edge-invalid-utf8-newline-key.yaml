name: "\xff\u00e9ÿþ"
"k\ney": 1
