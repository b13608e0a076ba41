"""vtkPartAwareShapeDistribution from Python: the README's snippet, the table columns, and the
part-aware histogram of the T closer to the T's own (another seed) than to the snake's."""
import os
import sys

from partaware import (vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareShapeDistribution, vtkPartAwareVolumetricShapeImage)

from checks import DATA, check, finish

data = DATA


def histogram(name, seed=1, descriptor=vtkPartAwareShapeDistribution.METRIC):
    reader = vtkPartAwareOFFReader()
    reader.SetFileName(os.path.join(data, name))
    refs = vtkPartAwareReferencePoints()
    refs.SetInputConnection(reader.GetOutputPort())
    vsi = vtkPartAwareVolumetricShapeImage()
    vsi.SetInputConnection(refs.GetOutputPort(0))
    sd = vtkPartAwareShapeDistribution()
    sd.SetInputConnection(vsi.GetOutputPort(0))
    sd.SetDescriptor(descriptor)
    sd.SetSeed(seed)
    sd.Update()
    table = sd.GetOutputDataObject(0)
    check(table.GetNumberOfRows() == 64, "64 bins by default")
    centers = table.GetColumnByName("BinCenter")
    freq = table.GetColumnByName("Frequency")
    check(centers is not None and freq is not None, "BinCenter and Frequency columns")
    values = [freq.GetValue(i) for i in range(freq.GetNumberOfTuples())]
    check(abs(sum(values) - 1.0) < 1e-9, "frequencies sum to 1")
    check(abs(centers.GetValue(0) - 4.0 / 128) < 1e-12, "first bin centre R/(2B)")
    check(sd.GetNumberOfPairs() == 512 * 511 // 2, "S(S-1)/2 pairs")
    return values


def emd(p, q, width=4.0 / 64):
    total, cp, cq = 0.0, 0.0, 0.0
    for a, b in zip(p, q):
        cp += a
        cq += b
        total += abs(cp - cq) * width
    return total


t1 = histogram("t_shape.off", seed=1)
t2 = histogram("t_shape.off", seed=2)
snake = histogram("snake.off")
print("T vs T (other seed): %.4f, T vs snake: %.4f" % (emd(t1, t2), emd(t1, snake)))
check(emd(t1, t2) < 0.05, "two seeds on the T are close")
check(emd(t1, snake) > 3 * emd(t1, t2), "the snake is farther")
finish()
