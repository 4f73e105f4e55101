data: locations.pgm
locations: [corridor, roomA, roomB, closet]
polygons:
- [1, 99, 159, 99, 159, 67, 1, 67, 1, 99]
- [1, 67, 69, 67, 69, 1, 1, 1, 1, 67]
- [69, 67, 159, 67, 159, 1, 69, 1, 69, 67]
- [48, 68, 66, 68, 66, 66, 48, 66, 48, 68]
