data: locations.pgm
locations: [corridor, lab]
polygons:
- [1, 99, 159, 99, 159, 67, 46, 67, 46, 54, 22, 54, 22, 67, 1, 67, 1, 99]
- [1, 67, 159, 67, 159, 1, 1, 1, 1, 67]
