// ParaViz core: a rectangle of pixels of a sub-image.
#ifndef paraviz_PixelRectangle_h
#define paraviz_PixelRectangle_h

namespace paraviz
{

/**
 * A pixel rectangle [X0, X1) x [Y0, Y1) of a width x height viewport image (rows bottom to
 * top). Empty when X0 >= X1 or Y0 >= Y1.
 */
struct PixelRectangle
{
  int X0 = 0, Y0 = 0, X1 = 0, Y1 = 0;
  bool IsEmpty() const { return this->X0 >= this->X1 || this->Y0 >= this->Y1; }
  long long NumberOfPixels() const
  {
    return this->IsEmpty() ? 0
                           : static_cast<long long>(this->X1 - this->X0) * (this->Y1 - this->Y0);
  }
  /// The pixels of both (empty when they do not meet).
  PixelRectangle Intersect(const PixelRectangle& o) const
  {
    PixelRectangle r;
    r.X0 = this->X0 > o.X0 ? this->X0 : o.X0;
    r.Y0 = this->Y0 > o.Y0 ? this->Y0 : o.Y0;
    r.X1 = this->X1 < o.X1 ? this->X1 : o.X1;
    r.Y1 = this->Y1 < o.Y1 ? this->Y1 : o.Y1;
    return r;
  }
  bool operator==(const PixelRectangle& o) const
  {
    return this->X0 == o.X0 && this->Y0 == o.Y0 && this->X1 == o.X1 && this->Y1 == o.Y1;
  }
};

} // namespace paraviz

#endif
