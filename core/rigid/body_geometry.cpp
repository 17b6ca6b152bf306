#include "rigid/body_geometry.hpp"

#include <Eigen/Eigenvalues>

namespace swell {

MassProperties box_mass_properties(const std::vector<Box>& boxes, double density, int dimension) {
    MassProperties mp;
    std::vector<double> masses;
    for (const Box& b : boxes) {
        Eigen::Vector3d size = b.max - b.min;
        if (dimension == 2)
            size[2] = 1.0;
        const double m = density * size.prod();
        masses.push_back(m);
        mp.mass += m;
        mp.centre += m * 0.5 * (b.min + b.max);
    }
    mp.centre /= mp.mass;
    if (dimension == 2)
        mp.centre[2] = 0;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        Eigen::Vector3d size = boxes[k].max - boxes[k].min;
        Eigen::Vector3d c = 0.5 * (boxes[k].min + boxes[k].max);
        if (dimension == 2) {
            size[2] = 1.0;
            c[2] = 0;
        }
        const double m = masses[k];
        // A box about its own centre, then the parallel-axis theorem.
        Eigen::Matrix3d own = Eigen::Matrix3d::Zero();
        own(0, 0) = m / 12 * (size[1] * size[1] + size[2] * size[2]);
        own(1, 1) = m / 12 * (size[0] * size[0] + size[2] * size[2]);
        own(2, 2) = m / 12 * (size[0] * size[0] + size[1] * size[1]);
        const Eigen::Vector3d d = c - mp.centre;
        mp.inertia += own + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    // A body whose inertia is already diagonal in the scene's axes (any box
    // aligned with them) keeps those axes as its body frame, unsorted, so that
    // body-fixed coordinates in a scene (a controller's contact points) read
    // as scene coordinates relative to the centre of mass at t = 0.
    const double scale = mp.inertia.diagonal().cwiseAbs().maxCoeff();
    const Eigen::Matrix3d off_diagonal =
        mp.inertia - Eigen::Matrix3d(mp.inertia.diagonal().asDiagonal());
    if (off_diagonal.cwiseAbs().maxCoeff() <= 1e-12 * scale) {
        mp.principal_inertia = mp.inertia.diagonal();
        mp.principal_axes.setIdentity();
        return mp;
    }
    if (dimension == 2) {
        // Only the in-plane block mixes; keep z as the third principal axis.
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(mp.inertia.topLeftCorner<2, 2>());
        mp.principal_inertia << solver.eigenvalues()[0], solver.eigenvalues()[1], mp.inertia(2, 2);
        mp.principal_axes.setIdentity();
        mp.principal_axes.topLeftCorner<2, 2>() = solver.eigenvectors();
    } else {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(mp.inertia);
        mp.principal_inertia = solver.eigenvalues();
        mp.principal_axes = solver.eigenvectors();
    }
    // Eigenvectors come with arbitrary signs; make the frame right-handed.
    if (mp.principal_axes.determinant() < 0)
        mp.principal_axes.col(0) *= -1;
    return mp;
}

}  // namespace swell
