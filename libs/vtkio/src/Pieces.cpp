// The .pvtp of a parallel run's frame (Collection.hpp, writePieces).

#include "dem/caseio/AtomicFile.hpp"
#include "dem/vtkio/Collection.hpp"

#include "NumericArrays.hpp"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>
#include <vtkXMLPolyDataReader.h>

#include <sstream>
#include <stdexcept>

namespace dem::vtkio {

namespace {

void declare(std::ostringstream& out, vtkFieldData* data, char const* tag) {
    out << "    <" << tag << ">\n";
    for (int k = 0; k < data->GetNumberOfArrays(); ++k) {
        vtkDataArray* a = data->GetArray(k);
        if (a == nullptr || a->GetName() == nullptr) continue;
        out << "      <PDataArray type=\"" << detail::xmlTypeName(a->GetDataType()) << "\" Name=\"" << a->GetName()
            << "\" NumberOfComponents=\"" << a->GetNumberOfComponents() << "\"/>\n";
    }
    out << "    </" << tag << ">\n";
}

}  // namespace

void writePieces(std::filesystem::path const& pvtpFile, std::filesystem::path const& firstPiece,
                 std::vector<std::string> const& pieces) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(firstPiece.c_str());
    reader->Update();
    vtkPolyData* piece = reader->GetOutput();
    if (piece == nullptr || reader->GetErrorCode() != 0) throw std::runtime_error(firstPiece.string() + ": cannot be read");
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PPolyData GhostLevel=\"0\">\n";
    declare(out, piece->GetPointData(), "PPointData");
    declare(out, piece->GetCellData(), "PCellData");
    int const pointType = piece->GetPoints() != nullptr ? piece->GetPoints()->GetDataType() : VTK_DOUBLE;
    out << "    <PPoints>\n      <PDataArray type=\"" << detail::xmlTypeName(pointType) << "\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
    for (auto const& source : pieces) out << "    <Piece Source=\"" << source << "\"/>\n";
    out << "  </PPolyData>\n</VTKFile>\n";
    caseio::writeFileAtomically(pvtpFile, out.str());
}

}  // namespace dem::vtkio
